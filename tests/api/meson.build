test_api = executable('test_api',
  files('test_api_errors.cpp', 'test_golden_shared.cpp', 'test_rendered_sets.cpp'),
  dependencies : [catch_dep, mrt_dep, tools_common_dep, render_dep])
test('api', test_api, env : test_env, timeout : 1200)
