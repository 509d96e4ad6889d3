# The one place the version is written: mrt_version.h (MRT_VERSION_*) and
# the soname (libmrt.so.MAJOR) come from it. Bump the minor for additions,
# the major for anything that breaks a program built against an older header
# (README.md, "Versions and ABI").
project('mrt', ['c', 'cpp'],
  version : '1.0.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++17', 'c_std=c11', 'warning_level=2',
                     'buildtype=release', 'b_ndebug=if-release'])

# OpenCL 1.2 everywhere: the kernels are OpenCL C 1.2 and FPGA runtimes stop there.
add_project_arguments('-DCL_TARGET_OPENCL_VERSION=120', language : ['c', 'cpp'])

opencl = dependency('OpenCL')
opencv = dependency('opencv4', modules : ['opencv_core', 'opencv_imgproc', 'opencv_imgcodecs', 'opencv_videoio'])
threads = dependency('threads')
# nlohmann-json: ground-truth and pose JSON (tools, tests). A well-kept parser
# beats a hand-written one for files that come from other programs.
json = dependency('nlohmann_json')
catch2 = dependency('catch2', required : get_option('tests'))
aravis = dependency('aravis-0.8', required : get_option('aravis'))
protobuf_c = dependency('libprotobuf-c', required : get_option('publish'))
python = import('python').find_installation('python3')

public_inc = include_directories('include')
subdir('include/mrt')

subdir('kernels')
subdir('src')
subdir('tools')
if catch2.found()
  subdir('tests')
endif

install_headers('include/mrt/mrt.h', subdir : 'mrt')
# The marker contract the header cites, installed beside the library's docs.
install_data('docs/marker.md', install_dir : get_option('datadir') / 'doc' / 'mrt')
pkg = import('pkgconfig')
pkg.generate(libmrt,
  name : 'mrt',
  description : 'Multi-robot tracker: Bayer frames to robot poses on OpenCL',
  subdirs : [])

summary({
  'OpenCL' : opencl.found(),
  'OpenCV' : opencv.version(),
  'tests (Catch2)' : catch2.found(),
  'mrt-live (aravis)' : aravis.found(),
  'pose publishing (protobuf-c)' : protobuf_c.found(),
}, section : 'Features')
