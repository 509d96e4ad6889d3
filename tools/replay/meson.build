# mrt-replay: offline replay of recorded sessions. Everything but main() is a
# static library so tests/replay can unit-test the parts.
mrt_replay_lib = static_library('mrt_replay',
  files('replay_options.cpp', 'frame_source.cpp', 'frame_stream.cpp', 'pose_writer.cpp',
        'overlay_writer.cpp', 'progress.cpp', 'truth_scoring.cpp', 'replay_run.cpp'),
  dependencies : [mrt_dep, tools_common_dep, opencv, threads])
replay_dep = declare_dependency(link_with : mrt_replay_lib,
  include_directories : include_directories('.'),
  dependencies : [mrt_dep, tools_common_dep, opencv, threads])

mrt_replay_exe = executable('mrt-replay', files('mrt_replay.cpp'),
  dependencies : [replay_dep, mrt_dep, tools_common_dep, opencv, threads],
  install : true)
