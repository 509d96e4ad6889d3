# mrt-bench: libmrt vs the same pipeline in OpenCV, on frames it renders itself.
mrt_bench_exe = executable('mrt-bench',
  files('mrt_bench.cpp', 'bench_options.cpp', 'bench_frames.cpp', 'mrt_runner.cpp',
        'opencv_baseline.cpp', 'bench_report.cpp', 'bench_rig.cpp'),
  dependencies : [mrt_dep, render_dep, tools_common_dep, mrt_decode_opencv_dep, opencv, threads, json],
  install : true)
