# Decode tests: clustering, mosaic access, the pose decoder on the shared
# sample frames and, with our renderer, on every ID at many headings.
decode_test_src = files('test_support.cpp', 'test_clustering.cpp', 'test_mosaic_source.cpp',
                        'test_duplicates.cpp', 'test_id_elimination.cpp', 'test_cluster_split.cpp', 'test_decoder_samples.cpp', 'test_ringness.cpp',
                        'test_ring_locator.cpp', 'test_white_balance.cpp', 'test_image.cpp')
decode_test_deps = [catch_dep, mrt_decode_opencv_dep, json]
if is_variable('render_dep')
  decode_test_src += files('test_decoder_rendered.cpp')
  decode_test_deps += render_dep
endif
test_decode = executable('test_decode', decode_test_src,
  dependencies : decode_test_deps,
  override_options : test_build_options)
test('decode', test_decode, env : test_env, timeout : 600, priority : 5)  # long: early
# Not a test: per-robot decode cost and accuracy (timing, callgrind).
bench_decode = executable('bench_decode', files('bench_decode.cpp', 'test_support.cpp'),
  dependencies : [mrt_decode_dep, json])
