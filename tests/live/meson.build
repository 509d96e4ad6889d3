# mrt-live and SSL-Vision publishing. The camera tests run four aravis GigE
# Vision simulators in-process on 127.0.0.2..5 (in a namespace of their own
# when the host lacks those addresses) and mrt-live as a child process.
# mrt-publish's command line, table-tested (fast: no socket, no camera).
if publish_found
  test_mrt_publish_options = executable('test_mrt_publish_options', files('test_mrt_publish_options.cpp'),
    dependencies : [catch_dep, publish_dep],
    override_options : test_build_options)
  test('publish-options', test_mrt_publish_options, env : test_env, timeout : 30)
endif
if aravis.found()
  # protoc decodes the published packets in the live tests: required where
  # publishing is (-Dpublish=enabled, as CI builds), so that their SSL-Vision
  # checks cannot drop out unseen.
  protoc = find_program('protoc', required : get_option('publish').enabled())
  live_test_env = environment({
    'MRT_TESTDATA' : testdata_dir,
    'POCL_CACHE_DIR' : meson.project_build_root() / 'pocl-cache',
    'MRT_LIVE_BIN' : mrt_live_exe.full_path(),
    'MRT_REPLAY_BIN' : mrt_replay_exe.full_path(),
    'MRT_SSL_PROTO' : meson.project_source_root() / 'tools' / 'publish' / 'ssl_vision.proto',
    'MRT_SSL_TRACKED_PROTO' : meson.project_source_root() / 'tools' / 'publish' / 'ssl_tracked.proto',
  })
  if publish_found and protoc.found()
    live_test_env.set('MRT_PROTOC', protoc.full_path())
    live_test_env.set('MRT_PUBLISH_BIN', mrt_publish_exe.full_path())
  elif publish_found
    message('protoc not found: SSL-Vision packets are not decoded in the live tests')
  endif

  test_live_units = executable('test_live_units', files('test_live_units.cpp'),
    dependencies : [catch_dep, live_dep],
  override_options : test_build_options)
  test('live-units', test_live_units, env : live_test_env, timeout : 60)

  test_support = static_library('live_test_support',
    files('fake_arena.cpp', 'live_test_util.cpp', 'ssl_text.cpp'),
    dependencies : [render_dep, tools_common_dep, aravis, json, catch2],
  override_options : test_build_options)
  test_support_dep = declare_dependency(link_with : test_support,
    dependencies : [render_dep, tools_common_dep, aravis, json, catch2])

  test_live_cameras = executable('test_live_cameras',
    files('test_live_main.cpp', 'test_live_cameras.cpp'),
    dependencies : [catch_dep, test_support_dep, threads],
  override_options : test_build_options)
  # Suite 'realtime': run alone, last (scripts/run-tests.sh).
  test('live-cameras', test_live_cameras, env : live_test_env, timeout : 300,
    depends : [mrt_live_exe, mrt_replay_exe], is_parallel : false, suite : 'realtime')

  if publish_found and protoc.found()
    test_publish = executable('test_publish',
      files('test_publish.cpp', 'test_geometry_packet.cpp', 'test_fuse.cpp'),
      dependencies : [catch_dep, test_support_dep, publish_dep, fuse_dep],
  override_options : test_build_options)
    publish_test_env = live_test_env
    publish_test_env.set('MRT_FUSE_BIN', mrt_fuse_exe.full_path())
    # Alone, as the camera tests: its publishers pace frames in real time.
    test('publish', test_publish, env : publish_test_env, timeout : 180,
      depends : [mrt_publish_exe, mrt_replay_exe, mrt_fuse_exe], is_parallel : false, suite : 'realtime')
  endif
endif
