# mrt-bench smoke tests: the quick run succeeds, and its JSON holds every
# field with plausible values (tests/bench/check_bench_json.py).
test('bench-smoke', mrt_bench_exe,
  args : ['--quick', '--sets', '1024x16', '--reps', '2', '--json', '-'],
  env : test_env, timeout : 600)
test('bench-json', python,
  args : [files('check_bench_json.py'), mrt_bench_exe],
  env : test_env, timeout : 600)
# Its command line, table-tested (fast: no frames, no device).
test_bench_options = executable('test_bench_options', files('test_bench_options.cpp'),
  dependencies : [catch_dep, bench_options_dep],
  override_options : test_build_options)
test('bench-options', test_bench_options, env : test_env, timeout : 30)
