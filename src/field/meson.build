# Calibrated cameras (issue 12): OpenCV's lens model and its inverse, camera
# rays onto the markers' plane, the field pose of a ring, the fusion of
# overlapping cameras. Plain C++: no OpenCV in libmrt (the tests compare
# with it).
mrt_field = static_library('mrt_field',
  files('lens_model.cpp', 'plane_ray.cpp', 'field_camera.cpp', 'overlap_fusion.cpp'),
  include_directories : [src_inc],
  cpp_args : fuzz_coverage_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_field_dep = declare_dependency(link_with : mrt_field, include_directories : [src_inc])
