# mrt-bench: libmrt vs the same pipeline in OpenCV, on frames it renders itself.
# Its command line in a library of its own, table-tested by tests/bench/test_bench_options.cpp.
mrt_bench_options_lib = static_library('mrt_bench_options', files('bench_options.cpp'),
  dependencies : [tools_common_dep], override_options : sanitized_cold_options)
bench_options_dep = declare_dependency(link_with : mrt_bench_options_lib,
  include_directories : include_directories('.'), dependencies : [tools_common_dep])
mrt_bench_exe = executable('mrt-bench',
  files('mrt_bench.cpp', 'bench_frames.cpp', 'mrt_runner.cpp',
        'opencv_baseline.cpp', 'bench_report.cpp', 'bench_rig.cpp'),
  dependencies : [bench_options_dep, mrt_dep, render_dep, tools_common_dep, core_keep_awake_dep, mrt_decode_opencv_dep, opencv, threads, json],
  install : true)
