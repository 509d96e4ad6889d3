#!/usr/bin/env bash
# The host code under sanitizers (issue 6): the hardening, decode, replay and
# API error tests and the fuzz corpora built with -Db_sanitize=address,undefined,
# then the multi-threaded decode under ThreadSanitizer. Only the executables
# these runs need are built, in build-asan/ and build-tsan/.
#   scripts/run-sanitizers.sh [asan|tsan|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
supp="$PWD/tests/hardening/sanitizer-suppressions"
jobs="$(nproc)"
# -O1 -g, the sanitizers' usual setting: -O2 doubles the build (Catch2's
# main alone takes ~3 minutes under ASan at -O2 here) for no extra findings.
# The features the sanitized tests do not use are left out as well.
setup_opts=(-Dbuildtype=custom -Doptimization=1 -Ddebug=true -Db_lundef=false
            -Daravis=disabled -Dpublish=disabled)

if [ "$what" = all ] || [ "$what" = asan ]; then
  [ -d build-asan ] || meson setup build-asan "${setup_opts[@]}" -Db_sanitize=address,undefined
  tests=(hardening hardening-cli decode replay-units
         fuzz-corpus-pgm fuzz-corpus-truth fuzz-corpus-replay_options fuzz-corpus-decode)
  ninja -C build-asan -j"$jobs" tests/hardening/test_hardening tests/hardening/test_hardening_cli \
    tools/replay/mrt-replay tests/decode/test_decode tests/replay/test_replay_units \
    tests/fuzz/fuzz_pgm_corpus tests/fuzz/fuzz_truth_corpus tests/fuzz/fuzz_replay_options_corpus \
    tests/fuzz/fuzz_decode_corpus
  export POCL_CACHE_DIR="$PWD/build-asan/pocl-cache"
  # Leaks and UB are failures; the suppressions name only the OpenCL stack.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  # No UBSan suppressions: it reports only in instrumented code, which is ours.
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  echo "== AddressSanitizer + UndefinedBehaviorSanitizer"
  meson test -C build-asan --no-rebuild --print-errorlogs --num-processes 1 "${tests[@]}"
fi

if [ "$what" = all ] || [ "$what" = tsan ]; then
  # ThreadSanitizer on the decode alone: PoCL's uninstrumented worker threads
  # would drown the report, and the decode is where our threads are.
  [ -d build-tsan ] || meson setup build-tsan "${setup_opts[@]}" -Db_sanitize=thread
  ninja -C build-tsan -j"$jobs" tests/hardening/test_decode_threads
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  echo "== ThreadSanitizer"
  meson test -C build-tsan --no-rebuild --print-errorlogs decode-threads
fi
