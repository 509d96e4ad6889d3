# The Python module `mrt`: the package python/mrt/ and the C extension
# mrt._mrt (python/src/), built by `pip install .` (meson-python).
#
# The extension links libmrt's own static parts (mrt_core, mrt_base: the
# objects libmrt.so is made of) rather than libmrt.so: one file inside the
# package, found from any cwd without an rpath into the build or a
# LD_LIBRARY_PATH, and no clash with another libmrt.so of another version
# that the process may load. Its version script exports PyInit__mrt only,
# so the C API it carries cannot interpose on (or be interposed by) a
# libmrt.so in the same process.
# The interpreter running meson (pip install .), or one named: the sanitizer
# builds (scripts/sanitizer-builds.sh) build the extension beside the rest,
# from the same instrumented objects, for the tests' venv.
if get_option('python_interpreter') == ''
  py = import('python').find_installation(pure : false)
else
  py = import('python').find_installation(get_option('python_interpreter'), pure : false)
endif
# numpy's headers by the interpreter's own numpy (meson's dependency('numpy')
# needs meson 1.4; Debian 12 has 1.0). As a plain -I: the venv holding numpy
# may sit inside the source tree (build/py-venv), which include_directories
# refuses.
numpy_include = run_command(py, '-c', 'import numpy; print(numpy.get_include())',
  check : true).stdout().strip()
numpy_dep = declare_dependency(compile_args : ['-I' + numpy_include])

extension_map = meson.current_source_dir() / 'src' / 'extension.map'
py.extension_module('_mrt',
  files('src/module.c', 'src/error.c', 'src/params.c', 'src/records.c', 'src/frame_view.c',
        'src/context.c', 'src/tracker.c', 'src/rig.c'),
  # mrt_core_dep: mrt_core (with mrt_base), the public headers, OpenCL and
  # the decoder: whatever libmrt.so is linked from.
  dependencies : [py.dependency(), numpy_dep, mrt_core_dep, threads],
  link_args : ['-Wl,--version-script=' + extension_map],
  link_depends : 'src/extension.map',
  # A C++ library inside: link with the C++ driver for its runtime.
  link_language : 'cpp',
  install : true,
  # pyproject installs this tag only (libmrt.so, mrt.h and mrt.pc stay out of the wheel).
  install_tag : 'python-runtime',
  subdir : 'mrt')
py.install_sources(files('mrt/__init__.py', 'mrt/rig_file.py'), subdir : 'mrt')
