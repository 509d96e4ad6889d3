# Program binaries from mrt-clc and the on-disk program cache, on PoCL.
programs_env = environment()
programs_env.set('MRT_TESTDATA', testdata_dir)
programs_env.set('POCL_CACHE_DIR', meson.project_build_root() / 'pocl-cache')
programs_env.set('MRT_PROGRAM_CACHE', 'off')
programs_env.set('MRT_CLC', mrt_clc_exe.full_path())
programs_env.set('MRT_PROGRAMS_WORKDIR', meson.current_build_dir() / 'work')
programs_env.set('MRT_REPLAY_BIN', mrt_replay_exe.full_path())
test_programs = executable('test_programs',
  files('programs_fixture.cpp', 'test_program_binary.cpp', 'test_program_cache.cpp',
        'test_stream_tracker.cpp'),
  include_directories : include_directories('../replay'),
  dependencies : [catch_dep, mrt_core_dep, render_dep, tools_common_dep, opencv, opencl],
  override_options : test_build_options)
# One of the longest suites: started first (priority, tests/stream/meson.build).
test('programs', test_programs, env : programs_env, depends : [mrt_clc_exe, mrt_replay_exe],
  timeout : 900, priority : 10)
# mrt-clc's command line, table-tested (fast: no device opened).
test_clc_options = executable('test_clc_options', files('test_clc_options.cpp'),
  dependencies : [catch_dep, clc_options_dep],
  override_options : test_build_options)
test('clc-options', test_clc_options, env : test_env, timeout : 30)
