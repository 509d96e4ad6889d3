#!/bin/sh
# The acceptance run of mrt-live (issue 4): four simulated 1024 x 1024
# GigE Vision cameras at 30 fps for 60 s through mrt-live; fails on any
# dropped frame or poses off the ground truth, and prints the counters and
# the tracker latency. Too long for every CI run, hence a script:
#
#   tests/live/soak.sh [BUILD_DIR]        (default: build)
#   MRT_LIVE_SOAK_S=20 tests/live/soak.sh  (a shorter run)
#   MRT_LIVE_SOAK_DEVICE=gpu tests/live/soak.sh
#   MRT_LIVE_SOAK_KEEP_AWAKE=0 tests/live/soak.sh  (mrt-live --keep-awake 0:
#     the cores sleep between frames)
#   MRT_LIVE_SOAK_TRIGGER=software tests/live/soak.sh  (the cameras triggered
#     together at 30 Hz; fails unless >= 99 % of the rounds every camera
#     took become arena frames)
# The hardening run (issue 6), ten minutes with 1 % of the packets lost:
#   MRT_LIVE_SOAK_S=600 MRT_LIVE_SOAK_LOSS=0.01 nice tests/live/soak.sh
# It prints mrt-live's summary (per camera completed/dropped frames, tracker
# latency), mrt-live's RSS (first, at 30 s, last, max), per camera the frames
# the simulators sent (whole and torn) against mrt-live's completed + dropped,
# and the accuracy; it fails on a crash, RSS growth past 16 MiB, a drop count
# that is not exact, or a pose from a torn frame.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
export MRT_LIVE_BIN="$build/tools/live/mrt-live"
export MRT_REPLAY_BIN="$build/tools/replay/mrt-replay"
export MRT_SSL_PROTO="$here/tools/publish/ssl_vision.proto"
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$build/pocl-cache}"
test -x "$MRT_LIVE_BIN" || { echo "soak.sh: $MRT_LIVE_BIN not built (aravis missing?)" >&2; exit 1; }
log="${TMPDIR:-/tmp}/mrt-live-soak.$$.log"
rc=0
"$build/tests/live/test_live_cameras" "[soak]" 2>&1 | tee "$log" || true
# tee hides the test's status: Catch2's last line says whether it passed.
grep -q "^All tests passed" "$log" || rc=1
echo "== soak summary (${MRT_LIVE_SOAK_S:-60} s, packet loss ${MRT_LIVE_SOAK_LOSS:-0})"
grep -E "camera [0-9]: [0-9]+ frames completed|^ +tracker: |^ +trigger: |^soak: |^camera [0-9]: sent" "$log" | sed 's/^ *//'
[ "$rc" = 0 ] && echo "soak: passed" || echo "soak: FAILED (see $log)"
[ "$rc" = 0 ] && rm -f "$log"
exit "$rc"
