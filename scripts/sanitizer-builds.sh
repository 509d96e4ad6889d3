# The sanitizer builds' settings, sourced by scripts/run-sanitizers.sh
# (build-asan/ and build-tsan/, GCC) and scripts/run-fuzz.sh (build-fuzz/,
# clang with libFuzzer). Each builds only the executables its runs need.

# -O1 -g, the sanitizers' usual setting: -O2 doubles the build for no extra
# findings. The tests' own code is -O0 there (tests/meson.build).
# Line tables only (-g1) for the reports' stack traces: full debug info
# makes the instrumented build a good part slower for nothing they print.
sanitizer_setup_opts=(-Dbuildtype=custom -Doptimization=1 -Ddebug=false -Dc_args=-g1 -Dcpp_args=-g1
                      -Db_lundef=false)

# mrt-live (aravis) and publishing (protobuf-c) in a sanitizer build: their
# own suites and mrt-live in the live tests run there. In CI
# (MRT_REQUIRE_ALL=1) they must be there; elsewhere where found.
sanitizer_live_features=(-Daravis=auto -Dpublish=auto)
[ "${MRT_REQUIRE_ALL:-0}" = 1 ] && sanitizer_live_features=(-Daravis=enabled -Dpublish=enabled)

# ASan + UBSan (GCC).
# GCC, not clang: measured here, a clang build of the same (with the fuzz
# targets' coverage) compiled about as long and ran the sanitized tests at
# half the speed (decode 61 s against 29 s). Not a unity build either
# (-Dunity=on, 8 files a unit): 759 s of CPU against 714 s for the same
# targets, the large units optimising slower than the files apart.
setup_asan_build() {
  [ -d build-asan ] || meson setup build-asan "${sanitizer_setup_opts[@]}" "${sanitizer_live_features[@]}" \
    -Db_sanitize=address,undefined
}

# The Python module's C extension (mrt._mrt: python/src with libmrt's own
# parts) under a sanitizer, in build-asan-py/ (address,undefined) and
# build-tsan-py/ (thread), configured by the meson of
# scripts/run-python-tests.sh's venv (build/py-venv): its interpreter has
# numpy, whose headers the extension needs (Debian's python3 has none), and
# the tests then run in that interpreter. Tools and tests off: only the
# extension and libmrt are built (~60 s here under ASan, ~20 s under TSan).
#   setup_python_build DIR SANITIZERS
python_venv=build/py-venv
setup_python_build() {
  [ -f "$1/build.ninja" ] || "$python_venv/bin/meson" setup "$1" "${sanitizer_setup_opts[@]}" \
    -Db_sanitize="$2" -Dpython=enabled -Dtools=false -Dtests=disabled -Daravis=disabled -Dpublish=disabled
}

# The extension built in the background at the lowest priority (beside the
# live tests, which are real time but checked for no margins under a
# sanitizer and leave a core idle a good part of the time), its log in
# build/DIR.log, its PID in python_build_pid (empty when there is no venv:
# run_python_tests then says so). Not in a subshell: finish_python_build
# waits for it.
#   start_python_build DIR SANITIZERS
start_python_build() {
  python_build_pid=""
  [ -x "$python_venv/bin/python" ] || return 0
  setup_python_build "$1" "$2" > "build/$1.log" 2>&1 || { cat "build/$1.log" >&2; exit 1; }
  nice -n 19 "$python_venv/bin/ninja" -C "$1" -j"$(nproc)" >> "build/$1.log" 2>&1 &
  python_build_pid=$!
}

# Waits for start_python_build's build (if any); fails with its log.
#   finish_python_build DIR
finish_python_build() {
  [ -n "${python_build_pid:-}" ] || return 0
  wait "$python_build_pid" || { cat "build/$1.log" >&2; echo "run-sanitizers: the Python extension's build in $1 failed" >&2; exit 1; }
}

# The libFuzzer targets (tests/fuzz) in build-fuzz/: clang, ASan + UBSan
# with UBSan's reports fatal at the check, -Dfuzzing=true (libFuzzer's
# coverage on the libraries they reach). -O0: the build is most of
# scripts/run-fuzz.sh's time, and fuzzing at -O0 finds what -O1 would.
setup_fuzz_build() {
  [ -f build-fuzz/build.ninja ] || CC=clang CXX=clang++ meson setup build-fuzz "${sanitizer_setup_opts[@]}" \
    -Doptimization=0 -Dc_args="-g1 -fno-sanitize-recover=undefined" \
    -Dcpp_args="-g1 -fno-sanitize-recover=undefined" -Daravis=disabled -Dpublish=disabled \
    -Db_sanitize=address,undefined -Dfuzzing=true
}

# Whether a build has a target, or a test, of this name (mrt-live and its
# suites only where aravis was found).
has_target() {
  meson introspect "$1" --targets | grep -q "\"name\": \"$2\""
}
has_test() {
  meson introspect "$1" --tests | grep -q "\"name\": \"$2\""
}

# The kernel caches (PoCL's and mrt's program cache) seeded from the normal
# build's, warm from scripts/run-tests.sh where it ran first: the kernels
# are the same whatever the host code is built with, and both caches check
# their keys. It saves the sanitized runs their kernel builds.
seed_kernel_caches() {
  for cache in pocl-cache program-cache; do
    if [ -d "build/$cache" ] && [ ! -e "$1/$cache" ]; then cp -r "build/$cache" "$1/$cache"; fi
  done
}

# The ninja targets that the named meson tests run (their executables and
# the tools they declare they depend on), from meson's own description of
# the build: one list of suites to keep, not a second one of targets.
#   targets_of_tests BUILD_DIR SUITE...
targets_of_tests() {
  local dir="$1"; shift
  python3 - "$dir" "$@" <<'PY'
import json, os, subprocess, sys
build, names = os.path.abspath(sys.argv[1]), set(sys.argv[2:])
def introspect(what):
    return json.loads(subprocess.run(["meson", "introspect", build, what], check=True,
                                     capture_output=True, text=True).stdout)
files = {t["id"]: t["filename"] for t in introspect("--targets")}
tests = {t["name"]: t for t in introspect("--tests")}
missing = sorted(names - tests.keys())
if missing:
    sys.exit("targets_of_tests: no test named " + ", ".join(missing) + " in " + build)
wanted = set()
for name in names:
    for dep in tests[name]["depends"]:
        wanted.update(os.path.relpath(f, build) for f in files[dep])
print("\n".join(sorted(wanted)))
PY
}
