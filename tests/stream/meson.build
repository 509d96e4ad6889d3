# The streaming (FPGA) form of the kernels, emulated on PoCL, against the
# NDRange form. Its programs (one per size) land in a program cache of its
# own, so that reruns skip the builds.
stream_env = environment()
stream_env.set('MRT_TESTDATA', testdata_dir)
stream_env.set('POCL_CACHE_DIR', meson.project_build_root() / 'pocl-cache')
stream_env.set('MRT_PROGRAM_CACHE', meson.current_build_dir() / 'program-cache')
test_stream = executable('test_stream',
  files('stream_runner.cpp', 'test_stream_pipeline.cpp'),
  dependencies : [catch_dep, mrt_core_dep, render_dep, opencv, opencl],
  override_options : test_build_options)
# priority: the longest suites start first (PoCL builds their programs), so
# that the short ones fill both cores around them instead of one core
# running a long one alone at the end.
test('stream', test_stream, env : stream_env, timeout : 900, priority : 10)
