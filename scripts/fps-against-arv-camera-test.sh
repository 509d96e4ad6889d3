#!/usr/bin/env bash
# Issue 15's check of mrt-live's figures against aravis' own tool: the
# summary's per-camera fps within 1 % of what arv-camera-test counts on the
# same cameras (both built from an aravis source tree: scripts/aravis-tools.sh).
# In a private network namespace (unshare -rn, loopback only) N fake cameras
# stream at the rate asked; arv-camera-test counts each one's frames for
# SECONDS, then mrt-live tracks them all for SECONDS.
#
#   scripts/fps-against-arv-camera-test.sh ARAVIS_SRC [CAMERAS [FPS [SECONDS [SIZE]]]]
#     ARAVIS_SRC: aravis' src/ folder (arvcameratest.c, arvfakegvcamera.c)
#     defaults: 1 camera, 30 fps, 20 s, 1024 x 1024
#   BUILD_DIR=build (where mrt-live is), KEEP=1 keeps the logs
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(cd "${1:?usage: $0 ARAVIS_SRC [CAMERAS [FPS [SECONDS [SIZE]]]]}" && pwd)
cameras=${2:-1} fps=${3:-30} seconds=${4:-20} size=${5:-1024}
live="$PWD/${BUILD_DIR:-build}/tools/live/mrt-live"
[ -x "$live" ] || { echo "fps-against-arv-camera-test: $live not built (aravis missing?)" >&2; exit 1; }
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
# shellcheck source=aravis-tools.sh
source scripts/aravis-tools.sh
build_aravis_tools "$src" "$work"
{
  echo "set -u"
  echo "cd '$work'"
  fake_cameras_script "$work" "$cameras" FPS
  cat <<EOF
# arv-camera-test on every camera at once, as mrt-live takes them.
acts=()
for i in \$(seq 0 $((cameras - 1))); do
  timeout -s INT $((seconds + 1)) ./arvcameratest -n Aravis-FPS\$i -f $fps -w $size -h $size > act\$i.log 2>&1 &
  acts+=(\$!)
done
wait "\${acts[@]}"
sleep 1
names=()
for i in \$(seq 0 $((cameras - 1))); do names+=(Aravis-FPS\$i); done
layout=()
[ "$cameras" -eq 1 ] || [ "$cameras" -eq 4 ] || layout=(--layout ${cameras}x1)
timeout $((seconds + 30)) "$live" --frequency $fps --width $size --height $size --duration $seconds \
  --quiet "\${layout[@]}" --output /dev/null "\${names[@]}" 2> live.err
echo "mrt-live rc=\$?"
kill "\${fakes[@]}"
EOF
} > "$work/run.sh"
unshare -rn bash "$work/run.sh"
status=0
for i in $(seq 0 $((cameras - 1))); do
  # arv-camera-test prints "N frames/s" once a second; its first and last
  # seconds are partial (start-up, the timeout).
  act=$(awk '/frames\/s/ {v[n++] = $1} END {s = 0; for (i = 1; i < n - 1; ++i) s += v[i]; if (n > 2) printf "%.2f", s / (n - 2); else print "none"}' "$work/act$i.log")
  mrt=$(grep -oE "camera $i: [0-9]+ frames completed \([0-9.]+ fps" "$work/live.err" | grep -oE "[0-9.]+ fps" | cut -d' ' -f1)
  python3 - "$i" "$act" "${mrt:-none}" <<'PY' || status=1
import sys
cam, act, mrt = sys.argv[1], sys.argv[2], sys.argv[3]
if "none" in (act, mrt):
    print(f"camera {cam}: arv-camera-test {act} fps, mrt-live {mrt} fps: no figure to compare")
    sys.exit(1)
off = 100 * (float(mrt) - float(act)) / float(act)
print(f"camera {cam}: arv-camera-test {float(act):.2f} fps (mean of its whole seconds), mrt-live {float(mrt):.2f} fps "
      f"(its summary): {off:+.2f} %{'' if abs(off) <= 1 else '  OUTSIDE 1 %'}")
sys.exit(0 if abs(off) <= 1 else 1)
PY
done
exit "$status"
