# Issue 11's robustness table (robustness_table.py, Python standard library
# only). `ninja -C build robustness-table` renders and tracks every row at
# full size and writes build/robustness-table.md and .json;
# scripts/robustness-table.sh does the same and passes options through.
robustness_table_py = files('robustness_table.py')
run_target('robustness-table',
  command : [python, robustness_table_py, '--render', mrt_render_exe, '--replay', mrt_replay_exe,
             '--out-dir', meson.project_build_root() / 'robustness-sets',
             '--markdown', meson.project_build_root() / 'robustness-table.md',
             '--json', meson.project_build_root() / 'robustness-table.json'],
  env : {'POCL_CACHE_DIR' : meson.project_build_root() / 'pocl-cache',
         'MRT_PROGRAM_CACHE' : meson.project_build_root() / 'program-cache'})
