# The tests' own code at -O1: it compiles in a fraction of -O3's time (Catch2's
# expansions above all) and runs about as fast, while the code under test, in
# the libraries, keeps the build's optimisation. The benchmarks (bench_*) keep
# it too: their counts and times are the library's.
# In the sanitizer builds it is -O0 (sanitized_cold_options, meson.build).
if sanitized_build
  test_build_options = sanitized_cold_options
else
  test_build_options = get_option('optimization') in ['2', '3', 's'] ? ['optimization=1'] : []
endif

# Catch2 v2 (Debian 12): one shared main, one executable per area.
# Catch2's main is not ours: not instrumented in the sanitizer builds, where it
# compiled for 88 s (15 s without); the tests' executables still run under the
# sanitizers' runtimes, which see every allocation.
catch_main = static_library('catch_main', files('catch_main.cpp'), dependencies : catch2,
  cpp_args : sanitized_build ? ['-fno-sanitize=all'] : [],
  override_options : test_build_options)
catch_dep = declare_dependency(link_with : catch_main, dependencies : catch2)
testdata_dir = meson.project_source_root() / '..' / 'shared' / 'testdata'
test_env = environment()
test_env.set('MRT_TESTDATA', testdata_dir)
test_env.set('POCL_CACHE_DIR', meson.project_build_root() / 'pocl-cache')
# Keep the program cache of test runs in the build tree, not in ~/.cache.
test_env.set('MRT_PROGRAM_CACHE', meson.project_build_root() / 'program-cache')

subdir('render')
subdir('decode')
subdir('kernels')
subdir('api')
subdir('replay')
subdir('robustness')
subdir('bench')
subdir('hardening')
subdir('stream')
subdir('programs')
subdir('fuzz')
subdir('live')
subdir('track')
subdir('calibration')
subdir('field')
