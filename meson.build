# The one place the version is written: mrt_version.h (MRT_VERSION_*) and
# the soname (libmrt.so.MAJOR) come from it. Bump the minor for additions,
# the major for anything that breaks a program built against an older header
# (README.md, "Versions and ABI").
project('mrt', ['c', 'cpp'],
  version : '1.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++17', 'c_std=c11', 'warning_level=2',
                     'buildtype=release', 'b_ndebug=if-release'])

# OpenCL 1.2 everywhere: the kernels are OpenCL C 1.2 and FPGA runtimes stop there.
add_project_arguments('-DCL_TARGET_OPENCL_VERSION=120', language : ['c', 'cpp'])
# The libFuzzer targets (tests/fuzz) fuzz the library and the tools' readers,
# so the libraries they reach carry libFuzzer's coverage hooks
# (fuzz_coverage_args, in src/ and tools/common, tools/replay); the sanitizer
# runtimes of the fuzzing build (build-fuzz/, scripts/sanitizer-builds.sh) answer them
# outside libFuzzer. Not the tests' own code, the renderer or the other
# tools: coverage there guides nothing and slows the sanitized tests.
fuzz_coverage_args = []
# The sanitizer builds (scripts/sanitizer-builds.sh) are -O1, but the code that
# does little per pixel there is -O0 (sanitized_cold_options): the tests' own
# code and the tools' parsers, writers and scoring. Instrumented at -O1 it
# compiled in 2.5 times the time (test_replay_cli.cpp: 64 s against 26 s
# under ASan + UBSan here), most of the sanitized build, and the sanitizers
# check it no less at -O0. The library and the renderer stay -O1.
sanitized_build = get_option('b_sanitize') != 'none'
sanitized_cold_options = sanitized_build ? ['optimization=0'] : []
if get_option('fuzzing')
  if meson.get_compiler('cpp').get_id() != 'clang'
    error('-Dfuzzing=true needs clang (libFuzzer): CC=clang CXX=clang++ meson setup ...')
  endif
  fuzz_coverage_args = ['-fsanitize=fuzzer-no-link']
endif

opencl = dependency('OpenCL')
opencv = dependency('opencv4', modules : ['opencv_core', 'opencv_imgproc', 'opencv_imgcodecs', 'opencv_videoio', 'opencv_calib3d'])
threads = dependency('threads')
build_tools = get_option('tools')
# The tests drive the tools (mrt-render frames, mrt-replay runs): no tests without them.
if get_option('tests').enabled() and not build_tools
  error('-Dtests=enabled needs -Dtools=true: the tests run the tools')
endif
catch2 = dependency('catch2', required : get_option('tests').disable_auto_if(not build_tools))
# nlohmann-json: ground-truth and pose JSON (tools, tests). A well-kept parser
# beats a hand-written one for files that come from other programs.
json = dependency('nlohmann_json', required : build_tools)
aravis = dependency('aravis-0.8', required : get_option('aravis').disable_auto_if(not build_tools))
protobuf_c = dependency('libprotobuf-c', required : get_option('publish').disable_auto_if(not build_tools))
python = import('python').find_installation('python3')

public_inc = include_directories('include')
subdir('include/mrt')

subdir('kernels')
subdir('src')
if build_tools
  subdir('tools')
endif
if catch2.found()
  subdir('tests')
endif
# The Python module `mrt` (pip install . builds only libmrt's parts and this).
if get_option('python').enabled()
  subdir('python')
endif

install_headers('include/mrt/mrt.h', 'include/mrt/mrt_cl.h', subdir : 'mrt')
# The marker contract the header cites, installed beside the library's docs.
install_data('docs/marker.md', 'docs/calibration.md', install_dir : get_option('datadir') / 'doc' / 'mrt', install_tag : 'doc')
pkg = import('pkgconfig')
pkg.generate(libmrt,
  name : 'mrt',
  description : 'Multi-robot tracker: Bayer frames to robot poses on OpenCL',
  subdirs : [])

summary({
  'OpenCL' : opencl.found(),
  'OpenCV' : opencv.version(),
  'tools' : build_tools,
  'tests (Catch2)' : catch2.found(),
  'Python module' : get_option('python').enabled(),
  'mrt-live (aravis)' : aravis.found(),
  'pose publishing (protobuf-c)' : protobuf_c.found(),
}, section : 'Features')
