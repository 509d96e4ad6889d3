#!/usr/bin/env bash
# Benchmark-style leak check (issue 6): mrt-replay on rendered frames for a
# long time (default 10 minutes), its resident memory sampled every second.
# Fails when memory grows past warm-up: the mean RSS of the last tenth of the
# run may exceed that of the second tenth by at most LIMIT_MIB (default 16).
# Not part of every CI run.
#   scripts/bench-replay-rss.sh [BUILD_DIR] [SECONDS] [LIMIT_MIB]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
seconds="${2:-600}"
limit_mib="${3:-16}"
replay="$build/tools/replay/mrt-replay"
render="$build/tools/mrt-render"
[ -x "$replay" ] && [ -x "$render" ] || { echo "build $build first (mrt-replay, mrt-render)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/mrt-rss.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$PWD/$build/pocl-cache"

"$render" --out "$work/frames" --frames 20 --width 1024 --height 1024 --robots 48 --seed 6 >/dev/null
# The folder many times over: one process, one tracker, frames without end.
inputs=()
for _ in $(seq 5000); do inputs+=("$work/frames"); done
# Its output is counted, not kept: one JSON line per frame tracked.
"$replay" --device "${MRT_DEVICE:-pocl}" --quiet "${inputs[@]}" 2>"$work/err" > >(wc -l >"$work/frames.count") &
pid=$!
: >"$work/rss"
for ((t = 0; t < seconds; ++t)); do
  sleep 1
  kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || break
  [ -n "$kb" ] || break
  echo "$t $kb" >>"$work/rss"
done
if ! kill -0 "$pid" 2>/dev/null; then
  wait "$pid" || true
  echo "mrt-replay ended before the $seconds s were up:" >&2
  cat "$work/err" >&2
  exit 1
fi
kill "$pid"
wait "$pid" 2>/dev/null || true
sleep 1  # lets wc write its count once the pipe closes
echo "frames tracked: $(cat "$work/frames.count" 2>/dev/null || echo '?')"

python3 - "$work/rss" "$limit_mib" <<'PY'
import sys
rows = [tuple(map(int, l.split())) for l in open(sys.argv[1])]
limit = float(sys.argv[2])
n = len(rows)
if n < 20:
    sys.exit(f"only {n} samples: run longer")
tenth = n // 10
mean = lambda part: sum(kb for _, kb in part) / len(part) / 1024
warm, last = mean(rows[tenth:2 * tenth]), mean(rows[-tenth:])
peak = max(kb for _, kb in rows) / 1024
print(f"replay RSS over {rows[-1][0] + 1} s: after warm-up {warm:.1f} MiB, "
      f"last tenth {last:.1f} MiB, growth {last - warm:+.1f} MiB, peak {peak:.1f} MiB")
sys.exit(0 if last - warm <= limit else f"RSS grew by more than {limit} MiB")
PY
