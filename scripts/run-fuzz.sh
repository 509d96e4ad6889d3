#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (Debian's
# libclang-rt-14-dev) and runs each for a bounded time on its seed corpus.
# Any crash, sanitizer report, leak, timeout or out-of-memory fails the run;
# the input that caused it is kept under build-fuzz/findings/.
# fuzz_track runs libmrt on OpenCL: PoCL (not instrumented) under ASan, as
# scripts/run-sanitizers.sh runs the hardening tests, with the same LSan
# suppressions (the OpenCL stack only).
#   scripts/run-fuzz.sh [SECONDS_PER_TARGET]   (default 30)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
out="$PWD/build-fuzz"
mkdir -p "$out/obj" "$out/findings"
CXX="${CXX_FUZZ:-clang++}"
# Host code only: OpenCV is linked as Debian ships it (not instrumented).
# No target_clones (src/decode/simd_loops.hpp): clang 14 refuses them on the
# decoder's function templates, and one clone is what fuzzing needs.
flags=(-std=c++17 -O0 -g1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
       -fno-sanitize-recover=undefined -DCL_TARGET_OPENCL_VERSION=120
       -DMRT_NO_SIMD_CLONES
       -I"$out/gen" -Iinclude -Isrc -Itools -Itools/common -Itools/replay $(pkg-config --cflags opencv4))
libs=($(pkg-config --libs opencv4) $(pkg-config --libs OpenCL) -pthread)
# The version header mrt.h includes, generated from its template with the
# version meson.build holds, as include/mrt/meson.build does.
mkdir -p "$out/gen/mrt"
version=$(meson introspect meson.build --projectinfo |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["version"])')
IFS=. read -r v_major v_minor v_patch <<<"$version"
sed -e "s/@MRT_VERSION_MAJOR@/$v_major/" -e "s/@MRT_VERSION_MINOR@/$v_minor/" \
    -e "s/@MRT_VERSION_PATCH@/$v_patch/" -e "s/@MRT_VERSION_STRING@/$version/" \
    include/mrt/mrt_version.h.in > "$out/gen/mrt/mrt_version.h.new"
cmp -s "$out/gen/mrt/mrt_version.h.new" "$out/gen/mrt/mrt_version.h" ||
  mv "$out/gen/mrt/mrt_version.h.new" "$out/gen/mrt/mrt_version.h"
rm -f "$out/gen/mrt/mrt_version.h.new"
grep -q "@" "$out/gen/mrt/mrt_version.h" && { echo "run-fuzz: mrt_version.h left a @VAR@ unset" >&2; exit 1; }
# The kernels, embedded as the meson build does (src/meson.build).
kernels=(kernels/prelude.cl kernels/segment.cl kernels/sobel.cl kernels/csw.cl kernels/cht.cl
         kernels/compact.cl kernels/stream_channels.cl kernels/stream_pipeline.cl)
python3 scripts/embed_kernels.py "$out/gen/kernel_sources.cpp.new" "${kernels[@]}"
cmp -s "$out/gen/kernel_sources.cpp.new" "$out/gen/kernel_sources.cpp" ||
  mv "$out/gen/kernel_sources.cpp.new" "$out/gen/kernel_sources.cpp"
rm -f "$out/gen/kernel_sources.cpp.new"

# The library sources the targets reach, compiled once and shared: the
# whole library (decoder, OpenCL runtime, detection, C API: their files
# change as they grow), the parsers and mrt-replay's frame readers.
common_src=(src/api/*.cpp src/cl/*.cpp src/detect/*.cpp src/decode/*.cpp src/track/*.cpp src/field/*.cpp "$out/gen/kernel_sources.cpp"
            tools/common/pgm_io.cpp tools/common/atomic_file.cpp tools/common/truth_json.cpp
            tools/common/strict_number.cpp tools/common/tracker_options.cpp tools/replay/replay_options.cpp
            tools/replay/frame_source.cpp tools/replay/frame_stream.cpp)
objs=()
pids=()
for src in "${common_src[@]}"; do
  obj="$out/obj/$(echo "${src#"$out"/}" | tr / _).o"
  objs+=("$obj")
  if [ ! -f "$obj" ] || [ "$src" -nt "$obj" ]; then
    "$CXX" "${flags[@]}" -c "$src" -o "$obj" &
    pids+=($!)
    # Two at a time: CI machines here have two cores.
    if [ "${#pids[@]}" -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
  fi
done
for p in "${pids[@]}"; do wait "$p"; done

# fuzz_track: the program cache in the build folder (PoCL's kernel build
# takes seconds, once), PoCL's own cache where the caller wants it.
export MRT_PROGRAM_CACHE="$out/program-cache"
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$out/pocl-cache}"
export LSAN_OPTIONS="suppressions=$PWD/tests/hardening/sanitizer-suppressions/lsan.supp:print_suppressions=0"
targets=(pgm truth replay_options decode png video track filter)
# Linked two at a time, then fuzzed two at a time: each libFuzzer run is one
# process on one core for a wall-clock time, so two in parallel on this
# machine's two cores halve the phase and give each target the same runs.
jobs=2
pids=()
for target in "${targets[@]}"; do
  "$CXX" "${flags[@]/fuzzer-no-link/fuzzer}" "tests/fuzz/fuzz_$target.cpp" "${objs[@]}" "${libs[@]}" \
    -o "$out/fuzz_$target" &
  pids+=($!)
  if [ "${#pids[@]}" -ge "$jobs" ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done

# One target's run; its exit status says whether it found a problem.
fuzz_one() {
  local target="$1" exe="$out/fuzz_$1"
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
