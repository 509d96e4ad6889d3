# Issue 11's imperfections swept at CI size through the robustness tool
# (check_sweep.py holds the thresholds), and the tool's own command line.
test('robustness-sweep', python,
  args : [files('check_sweep.py'), robustness_table_py, mrt_render_exe, mrt_replay_exe],
  env : test_env, suite : 'robustness', timeout : 900, priority : 5)  # long: early
test('robustness-tool', python,
  args : [files('check_robustness_tool.py'), robustness_table_py, mrt_render_exe, mrt_replay_exe],
  env : test_env, suite : 'robustness', timeout : 600)
