# Tests of tools/common (PGM, truth JSON, scorer) and tools/render.
test_render_exe = executable('test_render',
  files('test_pgm.cpp', 'test_truth.cpp', 'test_score.cpp', 'test_marker_geometry.cpp',
        'test_layout.cpp', 'test_agreement.cpp',
        'test_default_frames.cpp', 'test_optics_geometry.cpp',
        'test_optics_imaging.cpp', 'test_optics_presets.cpp', 'test_sequence.cpp',
        # The shared option layer, and mrt-render's options on it.
        'test_option_table.cpp', 'test_render_options.cpp'),
  dependencies : [catch_dep, render_dep, tools_common_dep, json],
  override_options : test_build_options)
test('render', test_render_exe, env : test_env, suite : 'render', timeout : 300, priority : 5)  # long: early
# The library's decoder on rendered sequences: misprints, hidden markers.
test_render_decode_exe = executable('test_render_decode', files('test_sequence_decode.cpp'),
  dependencies : [catch_dep, render_dep, tools_common_dep, mrt_dep],
  override_options : test_build_options)
test('render-sequence-decode', test_render_decode_exe, env : test_env, suite : 'render', timeout : 300,
  priority : 5)  # long: early
