# Calibrated cameras (issue 12): the field mapping of src/field against
# OpenCV (which libmrt does not link).
test_field_mapping = executable('test_field_mapping', files('test_field_mapping.cpp'),
  dependencies : [catch_dep, mrt_field_dep, opencv])
test('field-mapping', test_field_mapping, env : test_env, timeout : 60, suite : 'field')
