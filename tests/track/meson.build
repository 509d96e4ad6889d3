# The multi-robot filter (src/track/): its units, the C API's bad input, and
# the issue-13 targets on synthetic detection streams from known trajectories.
track_support = static_library('track_support',
  files('synthetic_world.cpp', 'detection_stream.cpp', 'track_scoring.cpp'),
  dependencies : [mrt_dep])
track_support_dep = declare_dependency(link_with : track_support, dependencies : [mrt_dep])
test_track = executable('test_track',
  files('test_filter_synthetic.cpp', 'test_filter_api.cpp'),
  dependencies : [catch_dep, track_support_dep, mrt_track_dep])
test('track', test_track, env : test_env, timeout : 120, suite : 'track')
# mrt-replay --track on the rendered sequence, scored by shared/tools/score_tracks.py.
test('track-seq16', python,
  args : [files('check_seq16_tracks.py'), mrt_replay_exe, testdata_dir,
          meson.project_source_root() / '..' / 'shared' / 'tools' / 'score_tracks.py'],
  env : test_env, depends : [mrt_replay_exe], timeout : 300, suite : 'track')
# Not a test: the filter's time per frame at 256 robots (issue 13: <= 0.1 ms).
bench_filter = executable('bench_filter', files('bench_filter.cpp'),
  dependencies : [track_support_dep])
