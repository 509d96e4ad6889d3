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

# ThreadSanitizer (GCC), in build-tsan/: the decode's and the trackers'
# threads, mrt-live (aravis and publishing on) and the Python extension.
setup_tsan_build() {
  [ -d build-tsan ] || meson setup build-tsan "${sanitizer_setup_opts[@]}" "${sanitizer_live_features[@]}" \
    -Db_sanitize=thread
}

# The ninja targets of build-tsan's runs, one a line.
tsan_targets() {
  targets_of_tests build-tsan decode-threads tracker-threads
  if has_target build-tsan mrt-live; then echo tools/live/mrt-live; fi
  python_extension_target build-tsan
}

# The Python module's C extension (mrt._mrt: python/src with libmrt's own
# parts) in a sanitizer build, from the same instrumented objects as the rest:
# built for the interpreter of scripts/run-python-tests.sh's venv
# (build/py-venv), which has numpy, whose headers the extension needs
# (Debian's python3 has none); the tests then run in that interpreter.
# Turns the module on in BUILD (once) and prints its ninja target; prints
# nothing when there is no venv (run_python_tests then says so).
#   python_extension_target BUILD
python_venv=build/py-venv
python_extension_target() {
  [ -x "$python_venv/bin/python" ] || return 0
  local interpreter="$PWD/$python_venv/bin/python"
  if ! meson introspect "$1" --buildoptions | python3 -c '
import json, sys
opts = {o["name"]: o["value"] for o in json.load(sys.stdin)}
sys.exit(0 if opts.get("python") == "enabled" and opts.get("python_interpreter") == sys.argv[1] else 1)' "$interpreter"; then
    meson configure "$1" -Dpython=enabled -Dpython_interpreter="$interpreter" > /dev/null
  fi
  # (Regenerated where the options changed, so that the target is there.)
  ninja -C "$1" build.ninja > /dev/null
  meson introspect "$1" --targets | python3 -c '
import json, os, sys
for t in json.load(sys.stdin):
    if t["name"] == "_mrt" or t["name"].startswith("_mrt."):
        print(os.path.relpath(t["filename"][0], os.path.abspath(sys.argv[1])))' "$1"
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
