# Program binaries from mrt-clc and the on-disk program cache, on PoCL.
programs_env = environment()
programs_env.set('MRT_TESTDATA', testdata_dir)
programs_env.set('POCL_CACHE_DIR', meson.project_build_root() / 'pocl-cache')
programs_env.set('MRT_PROGRAM_CACHE', 'off')
programs_env.set('MRT_CLC', mrt_clc_exe.full_path())
programs_env.set('MRT_PROGRAMS_WORKDIR', meson.current_build_dir() / 'work')
test_programs = executable('test_programs',
  files('programs_fixture.cpp', 'test_program_binary.cpp', 'test_program_cache.cpp'),
  dependencies : [catch_dep, mrt_core_dep, render_dep, opencv, opencl])
test('programs', test_programs, env : programs_env, depends : mrt_clc_exe, timeout : 900)
