# Decode tests: clustering, mosaic access, the pose decoder on the shared
# sample frames and (when the renderer is there) on rendered markers.
decode_test_src = files('test_support.cpp', 'test_decoder_samples.cpp')
decode_test_deps = [catch_dep, mrt_decode_dep, json]
test_decode = executable('test_decode', decode_test_src,
  dependencies : decode_test_deps)
test('decode', test_decode, env : test_env, timeout : 600)
