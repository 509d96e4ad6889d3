#!/usr/bin/env bash
# Rendered sequences with known trajectories for the track filter (issue 13):
#   scripts/render-sequence.sh PRESET OUT_DIR [more mrt-render options]
# Presets (both 30 fps, robots up to 340 px/s and 1.5 rad/s, a 2 ms shutter
# smearing markers along their velocity, 1 % of markers misprinted with one
# wrong cell, 2 % hidden, touching pairs in convoy, robots crossing seams):
#   small    like ../shared/testdata/seq16: 30 frames of 768², 12 robots, robot 2
#            (one of a touching pair) hidden 0.3 s (frames 10..18); ~1.5 s
#   arena64  the track filter's targets: 300 frames of 2048², 64 robots, robot 5
#            hidden 0.3 s (frames 100..108); ~75 s of CPU (add --frames 1000
#            for the issue's full run)
# Later options override the preset's (mrt-render --help lists them all).
# MRT_RENDER names the mrt-render binary (default: build/tools/mrt-render).
set -euo pipefail
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
if [ $# -lt 2 ] || [ "$1" = --help ] || [ "$1" = -h ]; then
  usage
  [ $# -ge 1 ] && { [ "$1" = --help ] || [ "$1" = -h ]; } && exit 0
  exit 2
fi
preset="$1"
out="$2"
shift 2
render="${MRT_RENDER:-$(dirname "$0")/../build/tools/mrt-render}"
if [ ! -x "$render" ]; then
  echo "render-sequence: no mrt-render at $render (build it: ninja -C build tools/mrt-render, or set MRT_RENDER)" >&2
  exit 2
fi
common=(--sequence --fps 30 --max-speed 340 --max-turn 1.5 --exposure-ms 2
        --misprint-fraction 0.01 --hide-fraction 0.02 --touching 0.3 --radius 13 --bayer GRBG)
case "$preset" in
  small) args=(--frames 30 --width 768 --height 768 --robots 12 --seed 16 --hide-robot 2:10:18) ;;
  arena64) args=(--frames 300 --width 2048 --height 2048 --robots 64 --seed 64 --hide-robot 5:100:108) ;;
  *) echo "render-sequence: unknown preset '$preset' (use small or arena64)" >&2; exit 2 ;;
esac
exec "$render" --out "$out" "${common[@]}" "${args[@]}" "$@"
