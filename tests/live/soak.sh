#!/bin/sh
# The acceptance run of mrt-live (issue 4): four simulated 1024 x 1024
# GigE Vision cameras at 30 fps for 60 s through mrt-live; fails on any
# dropped frame or poses off the ground truth, and prints the counters and
# the tracker latency. Too long for every CI run, hence a script:
#
#   tests/live/soak.sh [BUILD_DIR]        (default: build)
#   MRT_LIVE_SOAK_S=20 tests/live/soak.sh  (a shorter run)
#   MRT_LIVE_SOAK_DEVICE=gpu tests/live/soak.sh
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
export MRT_LIVE_BIN="$build/tools/live/mrt-live"
export MRT_REPLAY_BIN="$build/tools/replay/mrt-replay"
export MRT_SSL_PROTO="$here/tools/publish/ssl_vision.proto"
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$build/pocl-cache}"
test -x "$MRT_LIVE_BIN" || { echo "soak.sh: $MRT_LIVE_BIN not built (aravis missing?)" >&2; exit 1; }
exec "$build/tests/live/test_live_cameras" "[soak]"
