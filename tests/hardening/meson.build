# Hardening (issue 6): hostile input, saturation, leaks, threads. The same
# executables are built again with -Db_sanitize=address,undefined and, for
# the decode threads, with ThreadSanitizer (scripts/run-sanitizers.sh).
test_hardening = executable('test_hardening',
  files('test_api_table.cpp', 'test_file_table.cpp', 'test_meta_table.cpp', 'test_saturation.cpp',
        'test_leak_cycles.cpp'),
  include_directories : include_directories('..'),
  dependencies : [catch_dep, replay_dep, mrt_dep, tools_common_dep, render_dep, opencv, json,
                  threads],
  override_options : test_build_options)
test('hardening', test_hardening, env : test_env, timeout : 900)

test_hardening_cli = executable('test_hardening_cli', files('test_replay_table.cpp'),
  include_directories : include_directories('..'),
  dependencies : [catch_dep, tools_common_dep, opencv, json],
  override_options : test_build_options)
hardening_cli_env = environment({
  'MRT_TESTDATA' : testdata_dir,
  'POCL_CACHE_DIR' : meson.project_build_root() / 'pocl-cache',
  'MRT_REPLAY_BIN' : mrt_replay_exe.full_path(),
})
test('hardening-cli', test_hardening_cli, env : hardening_cli_env, depends : [mrt_replay_exe],
  timeout : 600)

# Trackers on separate threads (mrt.h's promise), its own executable so that
# scripts/run-sanitizers.sh runs it under ThreadSanitizer as well as ASan
# without building the whole hardening suite a third time.
test_tracker_threads = executable('test_tracker_threads', files('test_tracker_threads.cpp'),
  include_directories : include_directories('..'),
  dependencies : [catch_dep, mrt_dep, tools_common_dep, render_dep, threads],
  override_options : test_build_options)
test('tracker-threads', test_tracker_threads, env : test_env, timeout : 300)

# No OpenCL in it, so ThreadSanitizer sees only our threads and OpenCV's.
test_decode_threads = executable('test_decode_threads', files('test_decode_threads.cpp'),
  dependencies : [catch_dep, mrt_decode_dep, render_dep, threads],
  override_options : test_build_options)
test('decode-threads', test_decode_threads, env : test_env, timeout : 300)
