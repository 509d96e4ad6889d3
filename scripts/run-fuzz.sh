#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz and runs each for a bounded
# time on its seed corpus. meson builds them in build-fuzz/ (clang, ASan +
# UBSan, -Dfuzzing=true: libFuzzer's coverage on the libraries they reach),
# so the sources they need come from the meson files, not from a list kept
# here.
# Any crash, sanitizer report, leak, timeout or out-of-memory fails the run;
# the input that caused it is kept under build-fuzz/findings/.
# fuzz_track runs libmrt on OpenCL: PoCL (not instrumented) under ASan, as
# scripts/run-sanitizers.sh runs the hardening tests, with the same LSan
# suppressions (the OpenCL stack only).
#   scripts/run-fuzz.sh [SECONDS_PER_TARGET]   (default 30)
#   scripts/run-fuzz.sh --build-only            (the targets, not run: .ci/run
#                                                builds them beside TSan's run)
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=0
if [ "${1:-}" = --build-only ]; then build_only=1; shift; fi
seconds="${1:-30}"
out="$PWD/build-fuzz"
# shellcheck source=sanitizer-builds.sh
source scripts/sanitizer-builds.sh
setup_fuzz_build
mkdir -p "$out/findings"
targets=(pgm truth replay_options decode png video track filter)
ninja -C "$out" -j"$(nproc)" "${targets[@]/#/tests/fuzz/fuzz_}"
[ "$build_only" = 1 ] && exit 0

# fuzz_track: the fuzz build's kernel caches (seeded from the normal
# build's where it ran first: PoCL's kernel build takes seconds), PoCL's own
# where the caller wants it.
seed_kernel_caches "$out"
export MRT_PROGRAM_CACHE="$out/program-cache"
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$out/pocl-cache}"
export LSAN_OPTIONS="suppressions=$PWD/tests/hardening/sanitizer-suppressions/lsan.supp:print_suppressions=0"
# Fuzzed two at a time: each libFuzzer run is one process on one core for a
# wall-clock time, so two in parallel on this machine's two cores halve the
# phase and give each target the same runs.
jobs=2

# One target's run; its exit status says whether it found a problem.
fuzz_one() {
  local target="$1" exe="$out/tests/fuzz/fuzz_$1"
  # A scratch copy of the seeds: what libFuzzer adds must not land in git.
  local work="$out/corpus/$target"
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/"$target"/* "$work"/
  # The PNG and video readers are thin layers of checks over libpng and
  # FFmpeg: half the time covers them (hundreds of thousands and ~7000 runs).
  local t="$seconds"
  case "$target" in png | video) t=$(( seconds > 1 ? seconds / 2 : 1 )) ;; esac
  # -rss_limit_mb and -timeout turn a memory blow-up or a hang into a finding
  # (fuzz_track's tracker for each new frame size reached 1.5 GB in 15 s at
  # -O0 here, so 4 GB: two runs at once stay far inside this machine's 24);
  # halt_on_error makes UBSan reports fatal like ASan's.
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    "$exe" -max_total_time="$t" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$out/findings/${target}-" "$work" \
    >"$out/fuzz_$target.log" 2>&1
}

report() {
  local target="$1" rc="$2"
  if [ "$rc" != 0 ]; then
    echo "fuzz_$target FOUND A PROBLEM (log: $out/fuzz_$target.log):"
    grep -E "ERROR|runtime error|Test unit written|SUMMARY" "$out/fuzz_$target.log" | head -20
    status=1
  else
    echo "== fuzz_$target: $(grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/fuzz_$target.log" | tr '\n' ' ')"
  fi
}

status=0
running=()   # "pid:target"
for target in "${targets[@]}"; do
  fuzz_one "$target" &
  running+=("$!:$target")
  if [ "${#running[@]}" -ge "$jobs" ]; then
    first="${running[0]}"; running=("${running[@]:1}")
    rc=0; wait "${first%%:*}" || rc=$?
    report "${first#*:}" "$rc"
  fi
done
for entry in "${running[@]}"; do
  rc=0; wait "${entry%%:*}" || rc=$?
  report "${entry#*:}" "$rc"
done
exit "$status"
