# Catch2 v2 (Debian 12): one shared main, one executable per area.
catch_main = static_library('catch_main', files('catch_main.cpp'), dependencies : catch2)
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
