# Host-side clustering of centre candidates and per-robot pose decoding.
mrt_decode = static_library('mrt_decode',
  files('mosaic_source.cpp', 'clustering.cpp', 'ring_fit.cpp', 'disc_pixels.cpp',
        'heading_fit.cpp', 'barcode_reader.cpp', 'pose_decoder.cpp',
        'duplicate_filter.cpp', 'decode_all.cpp', 'cluster_split.cpp', 'worker_pool.cpp'),
  dependencies : [mrt_base_dep, opencv, threads],
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_decode_dep = declare_dependency(link_with : mrt_decode,
  dependencies : [mrt_base_dep, opencv, threads])
