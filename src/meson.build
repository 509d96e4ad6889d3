src_inc = include_directories('.')

# Status strings, last-error message, version, Bayer names: everything links this.
mrt_base = static_library('mrt_base',
  files('api/status.cpp', 'api/bayer_names.cpp'),
  include_directories : [public_inc, src_inc],
  cpp_args : fuzz_coverage_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_base_dep = declare_dependency(link_with : mrt_base,
  include_directories : [public_inc, src_inc])

# Host-side clustering and pose decoding (OpenCV, no OpenCL).
subdir('decode')
# The multi-robot filter (tracks over time).
subdir('track')
# Calibrated cameras: pixels -> field millimetres (issue 12).
subdir('field')

# The kernels, embedded into the library at build time.
kernel_sources_cpp = custom_target('kernel_sources',
  input : ['../scripts/embed_kernels.py'] + kernel_files,
  output : 'kernel_sources.cpp',
  command : [python, '@INPUT0@', '@OUTPUT@', kernel_files])

# OpenCL runtime, detection pipeline and the C API, as one internal library
# that the tests link whole; libmrt exports only the MRT_API symbols of it.
mrt_core = static_library('mrt_core',
  files(
    'cl/build_log.cpp',
    'cl/cl_error_names.cpp',
    'cl/device_select.cpp',
    'cl/device_tuning.cpp',
    'cl/program_binary.cpp',
    'cl/program_cache.cpp',
    'cl/runtime.cpp',
    'cl/stream_defines.cpp',
    'detect/circle_offsets.cpp',
    'detect/detection_pipeline.cpp',
    'detect/frame_detector.cpp',
    'detect/stream_detection_pipeline.cpp',
    'api/params.cpp',
    'api/context.cpp',
    'api/device_list.cpp',
    'api/tracker.cpp',
    'api/filter.cpp',
    'api/rig_calibration.cpp',
    'api/camera_tracking.cpp',
  ) + [kernel_sources_cpp],
  include_directories : [public_inc, src_inc],
  cpp_args : fuzz_coverage_args,
  dependencies : [opencl, mrt_decode_dep, mrt_track_dep, mrt_field_dep],
  link_with : [mrt_base],
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_core_dep = declare_dependency(link_with : mrt_core,
  include_directories : [public_inc, src_inc],
  dependencies : [opencl, mrt_decode_dep, mrt_track_dep, mrt_field_dep])

libmrt_map = meson.current_source_dir() / 'libmrt.map'
libmrt = library('mrt',
  link_whole : [mrt_core, mrt_base],
  link_args : ['-Wl,--version-script=' + libmrt_map],
  link_depends : 'libmrt.map',
  # No OpenCV: nothing in the library uses it (decode/image.hpp), and its
  # libraries would load X11, GLX, LAPACK and TBB into every embedder.
  dependencies : [opencl, threads],
  version : meson.project_version(),
  soversion : meson.project_version().split('.')[0],
  gnu_symbol_visibility : 'hidden',
  install : true)
mrt_dep = declare_dependency(link_with : libmrt, include_directories : public_inc)
