# The libFuzzer targets, built here with corpus_main.cpp instead of libFuzzer
# so every build (gcc, ASan) replays the seed corpus; with -Dfuzzing=true
# (clang: build-fuzz/, set up by scripts/sanitizer-builds.sh) each is also
# built with libFuzzer as fuzz_NAME, which scripts/run-fuzz.sh runs.
fuzz_corpus = meson.current_source_dir() / 'corpus'
fuzz_targets = {
  'pgm' : [files('fuzz_pgm.cpp'), [tools_common_dep]],
  'truth' : [files('fuzz_truth.cpp'), [tools_common_dep]],
  'replay_options' : [files('fuzz_replay_options.cpp'), [replay_dep, mrt_core_dep]],
  'decode' : [files('fuzz_decode.cpp'), [mrt_decode_dep]],
  'png' : [files('fuzz_png.cpp'), [replay_dep, tools_common_dep]],
  'video' : [files('fuzz_video.cpp'), [replay_dep, tools_common_dep]],
  # Through libmrt's C API on OpenCL (PoCL in the tests).
  'track' : [files('fuzz_track.cpp'), [mrt_dep]],
  # The multi-robot filter through the C API (no OpenCL).
  'filter' : [files('fuzz_filter.cpp'), [mrt_dep]],
}
# The corpus replayers' main, compiled once for all of them.
fuzz_corpus_main = static_library('fuzz_corpus_main', files('corpus_main.cpp'),
  override_options : test_build_options)
foreach name, t : fuzz_targets
  exe = executable('fuzz_' + name + '_corpus', t[0], dependencies : t[1], link_with : fuzz_corpus_main,
    override_options : test_build_options)
  test('fuzz-corpus-' + name, exe, args : [fuzz_corpus / name], env : test_env, timeout : 120)
  if get_option('fuzzing')
    executable('fuzz_' + name, t[0], dependencies : t[1], cpp_args : fuzz_coverage_args,
      link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
