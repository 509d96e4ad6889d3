# SSL-Vision pose publishing (mrt-live --publish, mrt-publish for replays).
# The C code of the messages is generated from ssl_vision.proto at build time.
protoc_c = find_program('protoc-c', required : get_option('publish'))
publish_found = protobuf_c.found() and protoc_c.found()
if publish_found
  ssl_vision_pb_c = custom_target('ssl_vision_pb_c',
    input : 'ssl_vision.proto',
    output : ['ssl_vision.pb-c.c', 'ssl_vision.pb-c.h'],
    command : [protoc_c, '--proto_path=@CURRENT_SOURCE_DIR@', '--c_out=@OUTDIR@', '@INPUT@'])
  ssl_vision_proto = files('ssl_vision.proto')
  # The SSL tracked format (TrackerWrapperPacket): --publish-tracked.
  ssl_tracked_pb_c = custom_target('ssl_tracked_pb_c',
    input : 'ssl_tracked.proto',
    output : ['ssl_tracked.pb-c.c', 'ssl_tracked.pb-c.h'],
    command : [protoc_c, '--proto_path=@CURRENT_SOURCE_DIR@', '--c_out=@OUTDIR@', '@INPUT@'])
  mrt_publish_lib = static_library('mrt_publish',
    files('ssl_publisher.cpp', 'publish_options.cpp', 'tracked_packet.cpp', 'geometry_packet.cpp',
          'detection_sender.cpp', 'mrt_publish_options.cpp'),
    ssl_vision_pb_c, ssl_tracked_pb_c,
    dependencies : [mrt_base_dep, tools_common_dep, rig_file_dep, protobuf_c])
  publish_dep = declare_dependency(link_with : mrt_publish_lib,
    include_directories : include_directories('.'),
    sources : [ssl_vision_pb_c[1], ssl_tracked_pb_c[1]],
    dependencies : [mrt_base_dep, tools_common_dep, rig_file_dep, protobuf_c])
  mrt_publish_exe = executable('mrt-publish', files('mrt_publish.cpp'),
    dependencies : [publish_dep, json], install : true)
endif
