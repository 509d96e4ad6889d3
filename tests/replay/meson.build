# mrt-replay: unit tests of its parts, and end-to-end runs of the binary.
test_replay_units = executable('test_replay_units',
  files('test_replay_options.cpp', 'test_option_table.cpp', 'test_frame_sources.cpp', 'test_writers.cpp',
        'test_progress.cpp', 'test_tracking_summary.cpp', 'test_capture_times.cpp'),
  dependencies : [catch_dep, replay_dep, tools_common_dep, opencv, json, threads],
  override_options : test_build_options)
test('replay-units', test_replay_units, env : test_env, timeout : 120)

test_replay_cli = executable('test_replay_cli', files('test_replay_cli.cpp'),
  dependencies : [catch_dep, tools_common_dep, opencv, json],
  override_options : test_build_options)
# Its own environment rather than a modified test_env, which other areas share.
replay_cli_env = environment({
  'MRT_TESTDATA' : testdata_dir,
  'POCL_CACHE_DIR' : meson.project_build_root() / 'pocl-cache',
  'MRT_REPLAY_BIN' : mrt_replay_exe.full_path(),
  'MRT_RENDER_BIN' : mrt_render_exe.full_path(),
})
test('replay-cli', test_replay_cli, env : replay_cli_env, depends : [mrt_replay_exe, mrt_render_exe],
  timeout : 900)
# Calibrated cameras (issue 12): rig4 replayed with its true calibration,
# scored by shared/tools/score.py on the field (a second or two).
test('replay-rig4-field', python,
  args : [files('check_rig4_field.py'), mrt_replay_exe, testdata_dir / 'rig4',
          meson.project_source_root() / '..' / 'shared' / 'tools' / 'score.py'],
  env : test_env, depends : [mrt_replay_exe], timeout : 300, suite : 'field')
