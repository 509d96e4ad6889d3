test_api = executable('test_api',
  files('test_api_errors.cpp', 'test_api_promises.cpp', 'test_abi.cpp', 'test_device_list.cpp', 'test_golden_shared.cpp',
        'test_rendered_sets.cpp', 'test_cl_interop.cpp', 'test_submit_collect.cpp', 'test_api_calibration.cpp'),
  dependencies : [catch_dep, mrt_dep, tools_common_dep, render_dep, opencl, rig_file_dep],
  override_options : test_build_options)
test('api', test_api, env : test_env, suite : 'api', timeout : 1200)

# The public header from plain C11, linked to libmrt only (no C++ runtime of
# its own): version macros against mrt_version(), an old params struct.
test_abi_c = executable('test_abi_c', files('test_abi_c.c'),
  c_args : ['-std=c11', '-Werror'],
  dependencies : [mrt_dep],
  override_options : test_build_options)
test('api-abi-c', test_abi_c, env : test_env, suite : 'api', timeout : 120)

# libmrt links no OpenCV (nor X11, GLX, LAPACK, TBB), and its .pc needs no
# opencv4.pc: readelf, ldd and pkg-config on the built library.
test('libmrt-deps', python,
  args : [files('check_libmrt_deps.py'), libmrt.full_path(),
          meson.project_build_root() / 'meson-private' / 'mrt.pc'],
  depends : libmrt, suite : 'api', timeout : 60)

# The marker contract mrt.h cites, installed with it, is the project's.
test('docs-marker', python,
  args : [files('check_marker_copy.py'), meson.project_source_root() / 'docs' / 'marker.md',
          testdata_dir / '..' / 'MARKER.md'],
  suite : 'api', timeout : 30)
