# The multi-robot filter (src/track/): its units, the C API's bad input, and
# the issue-13 targets on synthetic detection streams from known trajectories.
track_support = static_library('track_support',
  files('synthetic_world.cpp', 'detection_stream.cpp', 'track_scoring.cpp'),
  dependencies : [mrt_dep],
  override_options : test_build_options)
track_support_dep = declare_dependency(link_with : track_support, dependencies : [mrt_dep])
test_track = executable('test_track',
  files('test_filter_synthetic.cpp', 'test_filter_api.cpp', 'test_association.cpp'),
  dependencies : [catch_dep, track_support_dep, mrt_track_dep],
  override_options : test_build_options)
test('track', test_track, env : test_env, timeout : 120, suite : 'track')
# mrt-replay --track on seq16, scored by shared/tools/score_tracks.py.
score_tracks_py = meson.project_source_root() / '..' / 'shared' / 'tools' / 'score_tracks.py'
test('track-seq16', python,
  args : [files('check_seq16_tracks.py'), mrt_replay_exe, testdata_dir / 'seq16', score_tracks_py],
  env : test_env, depends : [mrt_replay_exe], timeout : 300, suite : 'track')
# Not a test: the filter's time per frame at 256 robots (issue 13: <= 0.1 ms).
bench_filter = executable('bench_filter', files('bench_filter.cpp'),
  dependencies : [track_support_dep])

# Rendered sequences for the track filter's tests (issue 13).
# render-seq-small: scripts/render-sequence.sh's `small` preset (like
# shared/testdata/seq16: 30 frames of 768², 12 robots at 30 fps, 1 % of
# markers misprinted, 2 % hidden, robot 2 hidden over frames 10..18) into
# build/tests/track/seq-small/. Not built by default: a test that replays it
# names it in `depends : render_seq_small` and reads
# render_seq_small.full_path(); `ninja -C build tests/track/seq-small` makes it
# by hand. About 1.5 s here.
render_seq_small = custom_target('render-seq-small',
  output : 'seq-small',
  command : [find_program('bash'), files('../../scripts/render-sequence.sh'), 'small', '@OUTPUT@'],
  env : {'MRT_RENDER' : mrt_render_exe.full_path()},
  depends : mrt_render_exe,
  build_by_default : false)
# The set against seq16 in kind (its keys, fps, stable IDs, hidden robots
# kept in truth, 2 R apart, speeds and steps as its velocities say).
test('render-seq-small', python,
  args : [files('check_sequence_set.py'), render_seq_small.full_path(), testdata_dir / 'seq16',
          '--frames', '30', '--robots', '12', '--max-speed', '340'],
  depends : render_seq_small, env : test_env, suite : 'render', timeout : 60)
# The filter through mrt-replay on the project renderer's sequence (a robot
# hidden 0.3 s must come back on its own track).
test('track-rendered', python,
  args : [files('check_seq16_tracks.py'), mrt_replay_exe, render_seq_small.full_path(), score_tracks_py,
          '--rendered'],
  env : test_env, depends : [mrt_replay_exe, render_seq_small], timeout : 300, suite : 'track')
