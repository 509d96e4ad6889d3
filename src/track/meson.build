# The multi-robot filter: tracks over time from each frame's poses (no
# OpenCL, no OpenCV: plain C++ the C API wraps in src/api/filter.cpp).
mrt_track = static_library('mrt_track',
  files('min_cost_assignment.cpp', 'association.cpp', 'id_vote.cpp', 'track_table.cpp'),
  include_directories : [src_inc],
  cpp_args : fuzz_coverage_args,
  gnu_symbol_visibility : 'hidden',
  pic : true)
mrt_track_dep = declare_dependency(link_with : mrt_track, include_directories : [src_inc])
