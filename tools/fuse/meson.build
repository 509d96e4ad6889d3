# mrt-fuse: SSL-Vision detections of several hosts -> one track set (issue 13).
if publish_found
  mrt_fuse_lib = static_library('mrt_fuse',
    files('detection_receiver.cpp', 'world_frame.cpp', 'fuse_options.cpp'),
    dependencies : [mrt_dep, publish_dep, tools_common_dep])
  fuse_dep = declare_dependency(link_with : mrt_fuse_lib,
    include_directories : include_directories('.'),
    dependencies : [mrt_dep, publish_dep, tools_common_dep])
  mrt_fuse_exe = executable('mrt-fuse', files('mrt_fuse.cpp'),
    dependencies : [fuse_dep, json], install : true)
endif
