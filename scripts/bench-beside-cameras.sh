#!/usr/bin/env bash
# Issue 15's latency target on a machine that also runs the cameras: mrt-live's
# latency in the soak (tests/live/soak.sh) includes the CPU that the four
# simulated cameras and their receivers take from the tracker on the same
# cores. This runs mrt-bench's back-to-back latency under the same load, for
# the like-for-like ratio: four fake 1024 x 1024 cameras at 30 fps (8192-byte
# packets, as the soak), each received by aravis' arv-camera-test (the same
# aravis stream code mrt-live receives with), and mrt-bench 2048x64 beside
# them; then mrt-bench alone.
#
#   scripts/bench-beside-cameras.sh ARAVIS_SRC [REPS]   (default 300)
#   BUILD_DIR=build
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(cd "${1:?usage: $0 ARAVIS_SRC [REPS]}" && pwd)
reps=${2:-300}
bench="$PWD/${BUILD_DIR:-build}/tools/bench/mrt-bench"
[ -x "$bench" ] || { echo "bench-beside-cameras: $bench not built" >&2; exit 1; }
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/${BUILD_DIR:-build}/pocl-cache}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=aravis-tools.sh
source scripts/aravis-tools.sh
build_aravis_tools "$src" "$work"
bench_cmd=("$bench" --sets 2048x64 --no-opencv --reps "$reps" --inflight 1)
{
  echo "set -u"
  echo "cd '$work'"
  fake_cameras_script "$work" 4 LOAD
  cat <<EOF
acts=()
for i in 0 1 2 3; do
  ./arvcameratest -n Aravis-LOAD\$i -f 30 -w 1024 -h 1024 -i 8192 > act\$i.log 2>&1 &
  acts+=(\$!)
done
sleep 5
$(printf '%q ' "${bench_cmd[@]}") > bench_loaded.txt 2>&1
kill -INT "\${acts[@]}"; wait "\${acts[@]}"
kill "\${fakes[@]}"
EOF
} > "$work/run.sh"
unshare -rn bash "$work/run.sh"
"${bench_cmd[@]}" > "$work/bench_idle.txt" 2>&1
latency() { awk '/lat.avg/ {getline; print $(NF - 2), "ms mean,", $(NF - 1), "ms median,", $NF, "ms max"}' "$1"; }
echo "mrt-bench 2048x64 back to back beside four 30 fps cameras: $(latency "$work/bench_loaded.txt")"
echo "mrt-bench 2048x64 back to back alone:                     $(latency "$work/bench_idle.txt")"
for i in 0 1 2 3; do
  echo "camera $i as arv-camera-test counted it meanwhile: $(awk '/frames\/s/ {printf "%s ", $1}' "$work/act$i.log")"
done
