# mrt-clc's command line (tools/clc/clc_options), apart from its main so that
# tests/programs/test_clc_options.cpp can table-test it.
mrt_clc_options_lib = static_library('mrt_clc_options', files('clc_options.cpp'),
  dependencies : [mrt_core_dep, tools_common_dep], override_options : sanitized_cold_options)
clc_options_dep = declare_dependency(link_with : mrt_clc_options_lib,
  include_directories : include_directories('.'),
  dependencies : [mrt_core_dep, tools_common_dep])
