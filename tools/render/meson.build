# Synthetic frame renderer (our own implementation of shared/MARKER.md).
mrt_render = static_library('mrt_render',
  files('marker_model.cpp', 'distractor_shape.cpp', 'scene_layout.cpp', 'scene_truth.cpp',
        'tile_lens.cpp', 'marker_view.cpp', 'optics_spec.cpp',
        'floor_texture.cpp', 'marker_renderer.cpp',
        'sequence_spec.cpp', 'sequence_motion.cpp', 'sequence_faults.cpp', 'sequence_scene.cpp',
        # Calibrated rigs (issue 12): one field scene through N cameras, chessboards.
        'rig_layout.cpp', 'pixel_rays.cpp', 'sensor_mosaic.cpp', 'rig_scene.cpp', 'chessboard_scene.cpp',
        'rig_set_writer.cpp'),
  dependencies : [tools_common_dep, rig_file_dep, opencv])
# mrt-render's command line (tests/render/test_render_options.cpp): cold
# code, -O0 in the sanitizer builds (sanitized_cold_options).
mrt_render_options = static_library('mrt_render_options', files('render_options.cpp'),
  dependencies : [tools_common_dep, rig_file_dep, opencv],
  override_options : sanitized_cold_options)
render_dep = declare_dependency(link_with : [mrt_render, mrt_render_options],
  include_directories : include_directories('.'),
  dependencies : [tools_common_dep, rig_file_dep, opencv])
