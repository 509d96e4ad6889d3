#!/usr/bin/env bash
# The host code under sanitizers (issues 6, 16): the host-side suites, the
# fuzz corpora, mrt-live in the live tests and the Python module's tests
# built with -Db_sanitize=address,undefined, then the threaded
# tests (decode, trackers on threads), mrt-live's threads (in the live
# tests) and the Python module's tests under ThreadSanitizer. Only the executables these runs need are built, in
# build-asan/ and build-tsan/, set up as scripts/sanitizer-builds.sh says.
#   scripts/run-sanitizers.sh [asan|tsan|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
supp="$PWD/tests/hardening/sanitizer-suppressions"
jobs="$(nproc)"
# shellcheck source=sanitizer-builds.sh
source scripts/sanitizer-builds.sh

# The live tests of the normal build (scripts/run-tests.sh builds it first)
# with mrt-live from a sanitizer build: camera channels, the session loop
# that matches, tracks and writes, libmrt's decode threads, the publisher.
# The test program itself, which runs the aravis simulators, stays
# uninstrumented: that is aravis and GLib, not ours. mrt-live runs as a
# child of the test with its stderr captured, so the sanitizer writes its
# reports to files in BUILD/live-reports (the caller's *SAN_OPTIONS
# log_path), and any report fails the run.
#   run_live_tests BUILD NAME CATCH_FILTER
run_live_tests() {
  local build="$1" name="$2" filter="$3"
  if ! has_target "$build" mrt-live; then
    echo "== $name: mrt-live not built (aravis missing), live run skipped"
    # In CI every suite is required.
    if [ "${MRT_REQUIRE_ALL:-0}" = 1 ]; then
      echo "run-sanitizers: mrt-live is required (MRT_REQUIRE_ALL=1) but aravis is missing" >&2
      exit 1
    fi
    return 0
  fi
  [ -x build/tests/live/test_live_cameras ] || ninja -C build -j"$jobs" tests/live/test_live_cameras \
    tools/replay/mrt-replay
  echo "== $name: mrt-live in the live tests"
  local live_env=(MRT_TESTDATA="$(cd .. && pwd)/shared/testdata"
                  MRT_LIVE_BIN="$PWD/$build/tools/live/mrt-live"
                  MRT_REPLAY_BIN="$PWD/build/tools/replay/mrt-replay"
                  MRT_SSL_PROTO="$PWD/tools/publish/ssl_vision.proto"
                  POCL_CACHE_DIR="$PWD/build/pocl-cache")
  if command -v protoc >/dev/null; then
    live_env+=(MRT_PROTOC="$(command -v protoc)")
  elif [ "${MRT_REQUIRE_ALL:-0}" = 1 ]; then
    # (Without it the live tests leave their SSL-Vision checks out.)
    echo "run-sanitizers: protoc is required (MRT_REQUIRE_ALL=1) but missing (protobuf-compiler)" >&2
    exit 1
  fi
  # The real-time margins, which a sanitized mrt-live misses on a loaded
  # machine, are not checked; everything else is (margins_checked() there).
  live_env+=(MRT_LIVE_SANITIZED=1)
  local rc=0
  env "${live_env[@]}" build/tests/live/test_live_cameras "$filter" || rc=$?
  if ls "$build"/live-reports/* >/dev/null 2>&1; then
    cat "$build"/live-reports/*
    echo "$name reported in mrt-live (above)" >&2
    exit 1
  fi
  [ "$rc" = 0 ] || { echo "live tests failed with mrt-live under $name" >&2; exit 1; }
}

# The Python module's tests (tests/python, as scripts/run-python-tests.sh
# runs them) with its C extension from a sanitizer build (build-asan,
# build-tsan; python_extension_target): the module's own C (argument
# and buffer checks, frame views, the tracker's lock and the GIL released
# around tracking) and libmrt under it. CPython is not instrumented, so the
# sanitizer runtimes are preloaded. pytest holds the tests' stderr, so the
# reports go to files in BUILD/python-reports (the *SAN_OPTIONS log_path
# set here), and any report fails the run.
#   run_python_tests BUILD NAME RUNTIME... [-- VAR=VALUE...]
run_python_tests() {
  local build="$1" name="$2"; shift 2
  local runtimes=() env_extra=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do runtimes+=("$(gcc -print-file-name="$1")"); shift; done
  [ $# -gt 0 ] && shift
  env_extra=("$@")
  if [ ! -x "$python_venv/bin/python" ]; then
    echo "== $name: no $python_venv (scripts/run-python-tests.sh makes it), Python module skipped"
    if [ "${MRT_REQUIRE_ALL:-0}" = 1 ]; then
      echo "run-sanitizers: the Python module's tests are required (MRT_REQUIRE_ALL=1) but $python_venv is missing" >&2
      exit 1
    fi
    return 0
  fi
  echo "== $name: the Python module's tests"
  local root="$PWD" pkg="$PWD/$build/package/mrt" reports="$PWD/$build/python-reports" extension rc=0
  extension=$(find "$build/python" -maxdepth 1 -name '_mrt*.so' | head -1)
  [ -n "$extension" ] || { echo "run-sanitizers: $build has no _mrt extension" >&2; exit 1; }
  rm -rf "$pkg" "$reports" && mkdir -p "$pkg" "$reports"
  cp python/mrt/*.py "$extension" "$pkg/"
  (cd build && env LD_PRELOAD="${runtimes[*]}" PYTHONPATH="$(dirname "$pkg")" \
    POCL_CACHE_DIR="$root/build/pocl-cache" MRT_PROGRAM_CACHE="$root/build/program-cache" \
    ASAN_OPTIONS="${ASAN_OPTIONS:-}:log_path=$reports/asan" UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:log_path=$reports/ubsan" \
    TSAN_OPTIONS="${TSAN_OPTIONS:-}:log_path=$reports/tsan" "${env_extra[@]}" \
    "$root/$python_venv/bin/python" -m pytest -q -p no:cacheprovider "$root/tests/python") || rc=$?
  if ls "$reports"/* >/dev/null 2>&1; then
    cat "$reports"/*
    echo "$name reported in the Python module's tests (above)" >&2
    exit 1
  fi
  [ "$rc" = 0 ] || { echo "the Python module's tests failed under $name" >&2; exit 1; }
}

if [ "$what" = all ] || [ "$what" = asan ]; then
  setup_asan_build
  # Every host-side suite but two: the checks of installed files
  # (libmrt-deps, docs-marker: Python reading files, none of our code runs).
  # The live cameras' suite runs below, with mrt-live under ASan
  # (run_live_tests). The robustness sweep (mrt-render and mrt-replay over
  # every imperfection) takes 52 s here, on one core beside the others.
  tests=(hardening hardening-cli tracker-threads decode-threads decode replay-units api api-abi-c render
         render-sequence-decode render-seq-small replay-cli replay-rig4-field track track-seq16 track-rendered
         rig-file field-mapping rig-scene calibrate-options calibrate-cli kernels stream programs clc-options bench-options
         robustness-tool robustness-sweep
         fuzz-corpus-pgm fuzz-corpus-truth fuzz-corpus-replay_options fuzz-corpus-decode fuzz-corpus-filter
         fuzz-corpus-png fuzz-corpus-video fuzz-corpus-track)
  # mrt-live's units and the publishing suites, where the build has them
  # (aravis, protobuf-c and protoc found; in CI they must be).
  for t in live-units publish-options publish; do
    if has_test build-asan "$t"; then
      tests+=("$t")
    elif [ "${MRT_REQUIRE_ALL:-0}" = 1 ]; then
      echo "run-sanitizers: suite $t is required (MRT_REQUIRE_ALL=1) but build-asan has none" >&2
      exit 1
    fi
  done
  mapfile -t targets < <(targets_of_tests build-asan "${tests[@]}")
  # The Python module's extension too, from the same objects.
  mapfile -t python_target < <(python_extension_target build-asan)
  ninja -C build-asan -j"$jobs" "${targets[@]}" "${python_target[@]}"
  seed_kernel_caches build-asan
  export POCL_CACHE_DIR="$PWD/build-asan/pocl-cache"
  # Leaks and UB are failures; the suppressions name only the OpenCL stack.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  # No UBSan suppressions: it reports only in instrumented code, which is ours.
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  echo "== AddressSanitizer + UndefinedBehaviorSanitizer"
  # Two at a time, as scripts/run-tests.sh runs them.
  meson test -C build-asan --no-rebuild --print-errorlogs --num-processes 2 "${tests[@]}"

  # mrt-live under ASan + UBSan in the live tests (run_live_tests above):
  # camera channels, the matcher, the session loop that tracks, records,
  # filters, publishes and writes, software triggers, a camera stopped and
  # reopened, a lost camera's black tiles, Ctrl-C, the refusals, the
  # calibrated rig's field poses and the lossy network's torn frames, with
  # their exact accounting (every [live] case; ~10 s for the lossy one,
  # which passed 14 of 14 runs here, 4 beside a busy loop).
  if has_target build-asan mrt-live; then ninja -C build-asan -j"$jobs" tools/live/mrt-live; fi
  # With MRT_TSAN_BUILD_BESIDE=1 (.ci/run, whose next phase is tsan) the
  # TSan build starts now, at the lowest priority, beside the live tests:
  # they are real time and leave a core idle much of the time (and check no
  # margins under a sanitizer). It holds build/tsan-build.lock, which the
  # tsan phase takes before it builds what is left; its log is
  # build/tsan-build-beside.log (a failure shows again in the tsan phase).
  if [ "${MRT_TSAN_BUILD_BESIDE:-0}" = 1 ]; then
    setup_tsan_build
    mapfile -t tsan_build_targets < <(tsan_targets)
    (
      flock 9
      nice -n 19 ninja -C build-tsan -j"$jobs" "${tsan_build_targets[@]}" > build/tsan-build-beside.log 2>&1 || true
    ) 9> build/tsan-build.lock &
  fi
  rm -rf build-asan/live-reports && mkdir -p build-asan/live-reports
  (
    export ASAN_OPTIONS="$ASAN_OPTIONS:log_path=$PWD/build-asan/live-reports/asan"
    export UBSAN_OPTIONS="$UBSAN_OPTIONS:log_path=$PWD/build-asan/live-reports/ubsan"
    run_live_tests build-asan "AddressSanitizer + UndefinedBehaviorSanitizer" "[live]"
  )
  # CPython's and numpy's own at-exit allocations are suppressed
  # (python-lsan.supp says which, and what that leaves unchecked).
  run_python_tests build-asan "AddressSanitizer + UndefinedBehaviorSanitizer" libasan.so libubsan.so -- \
    LSAN_OPTIONS="suppressions=$supp/python-lsan.supp:print_suppressions=0"
fi

if [ "$what" = all ] || [ "$what" = tsan ]; then
  # ThreadSanitizer on the decode alone: PoCL's uninstrumented worker threads
  # would drown the report, and the decode is where our threads are.
  # The same build holds mrt-live (aravis and publishing on) for the live run
  # below.
  setup_tsan_build
  # After the build started beside the ASan phase's live tests, if any
  # (MRT_TSAN_BUILD_BESIDE): it holds build/tsan-build.lock while it runs.
  exec 9> build/tsan-build.lock
  flock 9
  mapfile -t targets < <(tsan_targets)
  ninja -C build-tsan -j"$jobs" "${targets[@]}"
  flock -u 9
  seed_kernel_caches build-tsan
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  echo "== ThreadSanitizer"
  meson test -C build-tsan --no-rebuild --print-errorlogs decode-threads
  # Trackers on separate threads, on one shared context and on one each:
  # libmrt's host code instrumented, PoCL not (its worker threads hand
  # results over through pthread locks, which TSan intercepts, so a race
  # between our threads through a shared context still shows).
  echo "== ThreadSanitizer: trackers on separate threads"
  meson test -C build-tsan --no-rebuild --print-errorlogs tracker-threads

  # mrt-live's threads under TSan in the live tests (run_live_tests above).
  # Suppressions (tsan.supp) name only aravis, GLib and the OpenCL stack,
  # each with its reason.
  rm -rf build-tsan/live-reports && mkdir -p build-tsan/live-reports
  export TSAN_OPTIONS="halt_on_error=0:exitcode=66:second_deadlock_stack=1:suppressions=$supp/tsan.supp:print_suppressions=0"
  # Every live case, the lossy network's too; there one bound is left out
  # (MRT_LIVE_TSAN=1, completion_bound_checked() in the test says which and
  # why: it failed once under TSan for a frame aravis handed over), and the
  # normal and the ASan build's runs check it.
  (
    export TSAN_OPTIONS="$TSAN_OPTIONS:log_path=$PWD/build-tsan/live-reports/tsan"
    export MRT_LIVE_TSAN=1
    run_live_tests build-tsan ThreadSanitizer "[live]"
  )
  # Trackers on Python threads (test_threads.py: two trackers at once, one
  # tracker shared, taking turns by its lock with the GIL released) and the
  # rest of the module's tests. Removing the tracker's lock gives 66 reports.
  run_python_tests build-tsan ThreadSanitizer libtsan.so
fi
