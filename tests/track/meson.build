# Rendered sequences for the track filter's tests (issue 13).
# render-seq-small: scripts/render-sequence.sh's `small` preset (like
# shared/testdata/seq16: 30 frames of 768², 12 robots at 30 fps, 1 % of
# markers misprinted, 2 % hidden, robot 2 hidden over frames 10..18) into
# build/tests/track/seq-small/. Not built by default: a test that replays it
# names it in `depends : render_seq_small` and reads
# render_seq_small.full_path(); `ninja -C build tests/track/seq-small` makes it
# by hand. About 1.5 s here.
render_seq_small = custom_target('render-seq-small',
  output : 'seq-small',
  command : [find_program('bash'), files('../../scripts/render-sequence.sh'), 'small', '@OUTPUT@'],
  env : {'MRT_RENDER' : mrt_render_exe.full_path()},
  depends : mrt_render_exe,
  build_by_default : false)
# The set against seq16 in kind (its keys, fps, stable IDs, hidden robots
# kept in truth, 2 R apart, speeds and steps as its velocities say).
test('render-seq-small', python,
  args : [files('check_sequence_set.py'), render_seq_small.full_path(), testdata_dir / 'seq16',
          '--frames', '30', '--robots', '12', '--max-speed', '340'],
  depends : render_seq_small, env : test_env, suite : 'render', timeout : 60)
