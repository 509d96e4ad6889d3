# The version, written once in the top meson.build, generated into the
# installed header beside mrt.h (mrt.h includes it).
version_parts = meson.project_version().split('.')
mrt_version_conf = configuration_data()
mrt_version_conf.set('MRT_VERSION_MAJOR', version_parts[0])
mrt_version_conf.set('MRT_VERSION_MINOR', version_parts[1])
mrt_version_conf.set('MRT_VERSION_PATCH', version_parts[2])
mrt_version_conf.set('MRT_VERSION_STRING', meson.project_version())
mrt_version_h = configure_file(input : 'mrt_version.h.in', output : 'mrt_version.h',
  configuration : mrt_version_conf,
  install : true, install_dir : get_option('includedir') / 'mrt', install_tag : 'devel')
