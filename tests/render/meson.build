# Tests of tools/common (PGM, truth JSON, scorer) and tools/render.
test_render_exe = executable('test_render',
  files('test_pgm.cpp', 'test_truth.cpp', 'test_score.cpp', 'test_marker_geometry.cpp',
        'test_layout.cpp', 'test_agreement.cpp',
        'test_default_frames.cpp', 'test_optics_geometry.cpp',
        'test_optics_imaging.cpp', 'test_optics_presets.cpp', 'test_sequence.cpp'),
  dependencies : [catch_dep, render_dep, tools_common_dep, json])
test('render', test_render_exe, env : test_env, timeout : 300)
