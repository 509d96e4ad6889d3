# PGM frames, ground-truth JSON and the score.py port, shared by the tools and tests.
mrt_tools_common = static_library('mrt_tools_common',
  files('atomic_file.cpp', 'strict_number.cpp', 'pgm_io.cpp', 'truth_json.cpp', 'pose_score.cpp'),
  cpp_args : fuzz_coverage_args,
  override_options : sanitized_cold_options,
  dependencies : [mrt_base_dep, json])
tools_common_dep = declare_dependency(link_with : mrt_tools_common,
  include_directories : include_directories('.', '..'),
  dependencies : [mrt_base_dep, json])
# The rig calibration file (issue 12), read and written with OpenCV's
# cv::FileStorage, and its cameras' geometry (calib3d: projection, undistortion,
# ray-plane): its own library, so that the tools without cameras to map need no
# OpenCV through this one.
# rig_api: the file's numbers as mrt_tracker_set_calibration takes them.
mrt_rig_file = static_library('mrt_rig_file', files('rig_file.cpp', 'camera_geometry.cpp', 'rig_api.cpp'),
  override_options : sanitized_cold_options,
  dependencies : [opencv, mrt_base_dep])
rig_file_dep = declare_dependency(link_with : [mrt_rig_file, mrt_tools_common],
  include_directories : include_directories('.', '..'),
  dependencies : [opencv])
# The tracker options every tool that runs libmrt takes (mrt-replay,
# mrt-live): their own library, as they call libmrt for its defaults.
mrt_tracker_options = static_library('mrt_tracker_options', files('tracker_options.cpp'),
  cpp_args : fuzz_coverage_args,
  override_options : sanitized_cold_options,
  dependencies : [mrt_dep, tools_common_dep])
tracker_options_dep = declare_dependency(link_with : mrt_tracker_options,
  dependencies : [mrt_dep, tools_common_dep])
# Idle-priority threads that keep the cores from sleeping between frames
# (mrt-live --keep-awake, mrt-bench --paced; issue 15).
mrt_core_keep_awake = static_library('mrt_core_keep_awake', files('core_keep_awake.cpp'),
  override_options : sanitized_cold_options,
  dependencies : [threads])
core_keep_awake_dep = declare_dependency(link_with : mrt_core_keep_awake,
  include_directories : include_directories('.'),
  dependencies : [threads])
