subdir('common')
subdir('render')
# mrt-render: synthetic frames + ground truth (tools/render).
mrt_render_exe = executable('mrt-render', files('mrt-render.cpp'),
  dependencies : [render_dep, tools_common_dep], install : true)
subdir('bench')
subdir('publish')
subdir('replay')
subdir('robustness')
subdir('live')
subdir('fuse')
subdir('calibrate')
subdir('clc')
# mrt-clc: offline kernel builds, program binaries and their records.
mrt_clc_exe = executable('mrt-clc', files('mrt-clc.cpp'),
  dependencies : [clc_options_dep, opencv, threads], install : true)
