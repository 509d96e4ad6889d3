#!/usr/bin/env bash
# Benchmark-style leak check (issue 6): mrt-replay on rendered frames for a
# long time (default 10 minutes), its resident memory sampled every second.
# Fails when memory grows past warm-up (the mean RSS of the last tenth of the
# run may exceed that of the second tenth by at most LIMIT_MIB, default 16)
# or when any frame's robots differ from those of the first pass over the
# same frame. Prints frames, fps, accuracy (one pass scored against the
# truth), RSS first/last/max and the RSS series. Not part of every CI run.
#   scripts/bench-replay-rss.sh [BUILD_DIR] [SECONDS] [LIMIT_MIB]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
seconds="${2:-600}"
limit_mib="${3:-16}"
replay="$build/tools/replay/mrt-replay"
render="$build/tools/mrt-render"
[ -x "$replay" ] && [ -x "$render" ] || { echo "build $build first (mrt-replay, mrt-render)" >&2; exit 2; }
replay_abs="$(cd "$(dirname "$replay")" && pwd)/mrt-replay"
work="$(mktemp -d "${TMPDIR:-/tmp}/mrt-rss.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export POCL_CACHE_DIR="$PWD/$build/pocl-cache"

"$render" --out "$work/frames" --frames 20 --width 1024 --height 1024 --robots 48 --seed 6 >/dev/null
# The folder many times over: one process, one tracker, more frames than
# the run can track (up to 1000 fps of 20 frames a pass; the argument list
# stays far below ARG_MAX), so mrt-replay is still busy when the time is up.
passes=$(( (seconds * 1000) / 20 + 100 ))
inputs=()
for _ in $(seq "$passes"); do inputs+=(frames); done  # relative to $work: short
# The output is checked as it streams, not kept: every pass over the folder
# must give, frame by frame, the robots of the first pass (byte for byte),
# so the first pass's accuracy (scored below) is every frame's.
cat >"$work/check.awk" <<'AWK'
{
  ++n
  if (!match($0, /"source": "[^"]*"/)) { ++bad; next }
  src = substr($0, RSTART, RLENGTH)
  i = index($0, "\"robots\": "); j = index($0, ", \"flags\"")
  r = substr($0, i, j - i)
  if (!(src in first)) first[src] = r
  else if (first[src] != r) ++bad
}
END { print n + 0, bad + 0 > out }
AWK
(cd "$work" && exec "$replay_abs" --device "${MRT_DEVICE:-pocl}" --quiet "${inputs[@]}") 2>"$work/err" \
  > >(awk -v out="$work/frames.count" -f "$work/check.awk") &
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
  echo "mrt-replay ended before the $seconds s were up (after $(wc -l <"$work/rss") s):" >&2
  cat "$work/err" >&2
  exit 1
fi
kill "$pid"
wait "$pid" 2>/dev/null || true
# The checker writes its counts once the pipe closes.
for _ in $(seq 50); do [ -s "$work/frames.count" ] && break; sleep 0.2; done
read -r frames differing < "$work/frames.count" || { frames='?'; differing='?'; }
# Accuracy of one pass over the folder, scored against its truth files.
"$replay" --device "${MRT_DEVICE:-pocl}" --quiet --truth "$work/frames" \
  --truth-json "$work/score.json" "$work/frames" >/dev/null 2>"$work/score.err" ||
  { cat "$work/score.err" >&2; exit 1; }

python3 - "$work/rss" "$limit_mib" "$frames" "$differing" "$work/score.json" <<'PY'
import json, sys
rows = [tuple(map(int, l.split())) for l in open(sys.argv[1])]
limit = float(sys.argv[2])
frames, differing = sys.argv[3], sys.argv[4]
score = json.load(open(sys.argv[5]))
n = len(rows)
if n < 20:
    sys.exit(f"only {n} samples: run longer")
tenth = n // 10
mib = lambda kb: kb / 1024
mean = lambda part: sum(kb for _, kb in part) / len(part) / 1024
warm, last = mean(rows[tenth:2 * tenth]), mean(rows[-tenth:])
peak = max(kb for _, kb in rows)
secs = rows[-1][0] + 1
print(f"== mrt-replay RSS run: {secs} s, 1024 x 1024 frames with 48 robots, one tracker")
print(f"frames tracked: {frames} ({int(frames) / secs:.1f} fps)" if frames.isdigit() else f"frames tracked: {frames}")
print(f"frames whose robots differ from the first pass over the same frame: {differing}")
print("accuracy (one pass, vs truth): precision {:.3f} %, recall {:.3f} %, ID accuracy {:.3f} %, "
      "position RMS {:.3f} px, heading RMS {:.3f} deg".format(
          score.get("pooled_precision", float("nan")), score.get("pooled_recall", float("nan")),
          score.get("id_accuracy", float("nan")), score.get("pos_rms_px", float("nan")),
          score.get("heading_rms_deg", float("nan"))))
print(f"RSS first {mib(rows[0][1]):.1f} MiB, last {mib(rows[-1][1]):.1f} MiB, max {mib(peak):.1f} MiB; "
      f"mean after warm-up (2nd tenth) {warm:.1f} MiB, last tenth {last:.1f} MiB, "
      f"growth {last - warm:+.1f} MiB (limit {limit:g})")
step = 60 if secs >= 300 else 10
series = [f"{t}s {mib(kb):.1f}" for t, kb in rows if t % step == 0] + [f"{rows[-1][0]}s {mib(rows[-1][1]):.1f}"]
print(f"RSS every {step} s (MiB): " + ", ".join(series))
ok = last - warm <= limit and differing == "0"
sys.exit(0 if ok else ("RSS grew by more than %g MiB" % limit if last - warm > limit
                       else "some frames gave other robots than the first pass"))
PY
