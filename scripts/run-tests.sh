#!/usr/bin/env bash
# Builds mrt and runs the whole test suite on PoCL (the README's test command):
# the meson tests, then the Python package's (scripts/run-python-tests.sh).
# With MRT_REQUIRE_ALL=1 (as .ci/run sets it) every optional part is
# required: the build fails, naming the dependency, rather than leave out the
# suites that need Catch2, aravis or protobuf-c.
set -euo pipefail
cd "$(dirname "$0")/.."
features=()
if [ "${MRT_REQUIRE_ALL:-0}" = 1 ]; then
  features=(-Dtests=enabled -Daravis=enabled -Dpublish=enabled)
fi
if [ -d build ]; then
  # An existing build dir is reconfigured, so that it holds what is asked.
  [ "${#features[@]}" -eq 0 ] || meson configure build "${features[@]}"
else
  meson setup build "${features[@]}"
fi
build_start=$SECONDS
ninja -C build -j"$(nproc)"
echo "run-tests: build took $((SECONDS - build_start)) s"
tests_start=$SECONDS
export POCL_CACHE_DIR="$PWD/build/pocl-cache"
# Two tests at a time: most are one thread of host code or of PoCL's kernel
# compiler (the FPGA form's programs, the program cache), so two share this
# machine's two cores; those that stream or pace frames in real time (the
# live cameras, publishing) are marked is_parallel : false and run alone.
ran=0
count_ran() {
  ran=$((ran + $(python3 -c 'import json,sys; print(sum(1 for _ in open(sys.argv[1])))' build/meson-logs/testlog.json)))
}
if [ "$#" -gt 0 ]; then
  meson test -C build --print-errorlogs --num-processes 2 "$@"
  count_ran
else
  # The whole suite, and the Python package (pip install . into
  # build/py-venv, then pytest; scripts/run-python-tests.sh). The real-time
  # suites (suite 'realtime': the live cameras and publishing, which pace
  # frames and run alone) come last, with the package built beside them at
  # the lowest priority: they use a fifth of a core for a minute and a half
  # (measured here), and the package's build of libmrt takes the rest
  # instead of running after them.
  meson test -C build --print-errorlogs --num-processes 2 --no-suite realtime
  count_ran
  python_log=build/meson-logs/python-tests.txt
  nice -n 19 bash scripts/run-python-tests.sh > "$python_log" 2>&1 &
  python_pid=$!
  # From meson's description of the tests, not a pipe into grep -q (which
  # ends early, and under pipefail the listing's SIGPIPE read as "none").
  realtime=$(meson introspect build --tests | python3 -c \
    'import json,sys; print(sum(1 for t in json.load(sys.stdin) if "mrt:realtime" in t["suite"]))')
  if [ "${MRT_REQUIRE_ALL:-0}" = 1 ] && [ "$realtime" -eq 0 ]; then
    kill "$python_pid" 2>/dev/null || true
    echo "run-tests: no real-time suite (live cameras, publishing) in this build" >&2
    exit 1
  fi
  if [ "$realtime" -gt 0 ]; then
    meson test -C build --print-errorlogs --no-rebuild --suite realtime || {
      kill "$python_pid" 2>/dev/null || true; exit 1; }
    count_ran
  fi
  python_rc=0
  wait "$python_pid" || python_rc=$?
  cat "$python_log"
  [ "$python_rc" = 0 ] || { echo "run-tests: the Python package's tests failed" >&2; exit 1; }
  # The two runs together are every test the build defines.
  defined=$(meson introspect build --tests | python3 -c 'import json,sys; print(len(json.load(sys.stdin)))')
  if [ "$ran" -ne "$defined" ]; then
    echo "run-tests: $ran of the $defined tests defined ran" >&2
    exit 1
  fi
fi
# A run that ran nothing (a suite list that matched no test, a build that
# left the tests out) is not a pass.
if [ "$ran" -eq 0 ]; then
  echo "run-tests: no test ran" >&2
  exit 1
fi
echo "run-tests: $ran test(s) ran in $((SECONDS - tests_start)) s"
