# mrt-replay: offline replay of recorded sessions. Everything but main() is a
# static library so tests/replay can unit-test the parts.
# --publish (SSL-Vision packets) when tools/publish was built.
replay_publish_deps = publish_found ? [publish_dep] : []
replay_publish_args = publish_found ? ['-DMRT_REPLAY_PUBLISH=1'] : []
mrt_replay_lib = static_library('mrt_replay',
  files('replay_options.cpp', 'frame_source.cpp', 'frame_stream.cpp', 'pose_writer.cpp',
        'overlay_writer.cpp', 'progress.cpp', 'truth_scoring.cpp', 'tracking_tally.cpp',
        'likely_cause.cpp', 'track_stage.cpp', 'capture_times.cpp', 'replay_run.cpp'),
  cpp_args : replay_publish_args + fuzz_coverage_args,
  override_options : sanitized_cold_options,
  dependencies : [mrt_dep, tools_common_dep, tracker_options_dep, rig_file_dep, opencv, threads] + replay_publish_deps)
# The define travels with the dependency: ReplayOptions' layout depends on it.
replay_dep = declare_dependency(link_with : mrt_replay_lib,
  compile_args : replay_publish_args,
  include_directories : include_directories('.'),
  dependencies : [mrt_dep, tools_common_dep, tracker_options_dep, rig_file_dep, opencv, threads] + replay_publish_deps)

mrt_replay_exe = executable('mrt-replay', files('mrt_replay.cpp'),
  override_options : sanitized_cold_options,
  dependencies : [replay_dep, mrt_dep, tools_common_dep, opencv, threads],
  install : true)
