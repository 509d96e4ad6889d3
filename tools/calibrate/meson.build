# mrt-calibrate (issue 12): intrinsics from chessboards, extrinsics from known
# robots (found by libmrt through its C API) or floor points, merged into the
# rig file. Everything but main() is a static library for tests/calibration.
mrt_calibrate_lib = static_library('mrt_calibrate',
  files('calibrate_options.cpp', 'calibration_image.cpp', 'intrinsics_calibration.cpp', 'known_points.cpp',
        'robot_finder.cpp', 'extrinsics_solver.cpp', 'rig_merge.cpp'),
  override_options : sanitized_cold_options,
  dependencies : [mrt_dep, rig_file_dep, tools_common_dep, opencv, json])
calibrate_dep = declare_dependency(link_with : mrt_calibrate_lib,
  include_directories : include_directories('.'),
  dependencies : [mrt_dep, rig_file_dep, tools_common_dep, opencv, json])
mrt_calibrate_exe = executable('mrt-calibrate', files('mrt_calibrate.cpp'),
  override_options : sanitized_cold_options,
  dependencies : [calibrate_dep], install : true)
