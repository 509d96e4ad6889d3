# mrt-live: GigE Vision cameras through aravis, tracked live. Everything but
# main() is a static library so tests/live can test the parts.
if aravis.found()
  live_publish_deps = publish_found ? [publish_dep] : []
  live_args = ['-DMRT_LIVE_PUBLISH=' + (publish_found ? '1' : '0')]
  mrt_live_lib = static_library('mrt_live',
    files('live_options.cpp', 'camera_setup.cpp', 'camera_channel.cpp', 'frame_matcher.cpp',
          'arena_tracker.cpp', 'camera_limits.cpp', 'gvcp_control_probe.cpp', 'live_record.cpp', 'live_status.cpp', 'software_trigger.cpp', 'live_run.cpp'),
    cpp_args : live_args,
    dependencies : [replay_dep, mrt_dep, tools_common_dep, core_keep_awake_dep, aravis, json, threads] + live_publish_deps)
  live_dep = declare_dependency(link_with : mrt_live_lib,
    include_directories : include_directories('.'),
    compile_args : live_args,
    dependencies : [replay_dep, mrt_dep, tools_common_dep, core_keep_awake_dep, aravis, json, threads] + live_publish_deps)
  mrt_live_exe = executable('mrt-live', files('mrt_live.cpp'),
    dependencies : [live_dep], install : true)
endif
