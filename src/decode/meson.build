# Host-side clustering of centre candidates and per-robot pose decoding, in
# plain C++ (decode/image.hpp): no OpenCV, which would pull X11, GLX, LAPACK
# and TBB into every program that loads libmrt.
mrt_decode = static_library('mrt_decode',
  files('mosaic_source.cpp', 'clustering.cpp', 'ringness_image.cpp', 'ring_rays.cpp', 'ring_fit.cpp',
        'ring_locator.cpp', 'blur_model.cpp', 'marker_template.cpp', 'disc_pixels.cpp',
        'heading_fit.cpp', 'occluder_mask.cpp', 'barcode_reader.cpp', 'pose_decoder.cpp',
        'duplicate_filter.cpp', 'id_elimination.cpp', 'decode_all.cpp', 'cluster_split.cpp', 'worker_pool.cpp',
        'white_balance.cpp'),
  dependencies : [mrt_base_dep, threads],
  # The hot loops are plain C++ the compiler vectorises (simd_loops.hpp):
  # -fopenmp-simd lets their reductions vectorise (no OpenMP runtime),
  # -fno-math-errno their square roots (nothing here reads errno) and
  # -fno-trapping-math their float selects (nothing here traps on FP
  # exceptions).
  cpp_args : ['-fopenmp-simd', '-fno-math-errno', '-fno-trapping-math'] + fuzz_coverage_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_decode_dep = declare_dependency(link_with : mrt_decode,
  dependencies : [mrt_base_dep, threads])

# The OpenCV forms the tests and mrt-bench compare the decoder with: never
# linked into libmrt.
mrt_decode_opencv = static_library('mrt_decode_opencv', files('opencv_reference.cpp'),
  dependencies : [mrt_decode_dep, opencv],
  gnu_symbol_visibility : 'hidden')
mrt_decode_opencv_dep = declare_dependency(link_with : mrt_decode_opencv,
  dependencies : [mrt_decode_dep, opencv])
