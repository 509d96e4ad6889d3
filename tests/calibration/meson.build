# Calibrated cameras (issue 12): the rig calibration file.
test_rig_file = executable('test_rig_file', files('test_rig_file.cpp'),
  dependencies : [catch_dep, rig_file_dep])
test('rig-file', test_rig_file, env : test_env, timeout : 60, suite : 'calibration')
