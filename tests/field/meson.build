# Calibrated cameras (issue 12): the field mapping of src/field against
# OpenCV (which libmrt does not link).
test_field_mapping = executable('test_field_mapping', files('test_field_mapping.cpp'),
  dependencies : [catch_dep, mrt_field_dep, opencv],
  override_options : test_build_options)
test('field-mapping', test_field_mapping, env : test_env, timeout : 60, suite : 'field')
# Not a test: the mapping's cost per robot (issue 12: <= 2 us) and the frame
# rate calibrated against uncalibrated on rig4 (within 5 %). Not built by
# default (CI's 30 minutes are nearly spent): ninja -C build tests/field/bench_field.
bench_field = executable('bench_field', files('bench_field.cpp'),
  dependencies : [mrt_field_dep, mrt_dep, rig_file_dep, json],
  build_by_default : false)
