# Calibrated cameras (issue 12): the rig calibration file.
test_rig_file = executable('test_rig_file', files('test_rig_file.cpp'),
  dependencies : [catch_dep, rig_file_dep],
  override_options : test_build_options)
test('rig-file', test_rig_file, env : test_env, timeout : 60, suite : 'calibration')
# The renderer's calibrated-rig scenes: pixel truth against cv::projectPoints
# of the field truth, overlaps, rings where the lens model puts them.
test_rig_scene = executable('test_rig_scene', files('test_rig_scene.cpp'),
  dependencies : [catch_dep, render_dep, rig_file_dep, json],
  override_options : test_build_options)
test('rig-scene', test_rig_scene, env : test_env, timeout : 60, suite : 'calibration')
# mrt-calibrate's command line, table-tested (tools/calibrate/calibrate_options).
test_calibrate_options = executable('test_calibrate_options', files('test_calibrate_options.cpp'),
  dependencies : [catch_dep, calibrate_dep],
  override_options : test_build_options)
test('calibrate-options', test_calibrate_options, env : test_env, timeout : 30, suite : 'calibration')
# mrt-calibrate end to end on rendered rigs (chessboards, known robots found by
# libmrt on PoCL) and its table of bad input.
test_calibrate_cli = executable('test_calibrate_cli', files('test_calibrate_cli.cpp'),
  dependencies : [catch_dep, rig_file_dep, tools_common_dep, opencv, json],
  override_options : test_build_options)
calibrate_cli_env = environment({
  'MRT_TESTDATA' : testdata_dir,
  'POCL_CACHE_DIR' : meson.project_build_root() / 'pocl-cache',
  'MRT_PROGRAM_CACHE' : meson.project_build_root() / 'program-cache',
  'MRT_CALIBRATE_BIN' : mrt_calibrate_exe.full_path(),
  'MRT_RENDER_BIN' : mrt_render_exe.full_path(),
})
test('calibrate-cli', test_calibrate_cli, env : calibrate_cli_env, depends : [mrt_calibrate_exe, mrt_render_exe],
  timeout : 120, suite : 'calibration')
