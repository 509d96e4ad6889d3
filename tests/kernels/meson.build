# Every kernel against the plain host reference (tests/reference), on PoCL.
kernel_reference = static_library('kernel_reference',
  files('../reference/reference_kernels.cpp'),
  include_directories : [public_inc],
  dependencies : [mrt_base_dep],
  override_options : test_build_options)
kernel_reference_dep = declare_dependency(link_with : kernel_reference,
  include_directories : include_directories('../reference'))

test_kernels = executable('test_kernels',
  files(
    'test_segment_kernel.cpp',
    'test_sobel_kernel.cpp',
    'test_csw_kernel.cpp',
    'test_cht_kernel.cpp',
    'test_compact_kernel.cpp',
    'test_kernel_timings.cpp',
    'test_kernel_args.cpp',
    'test_circle_offsets.cpp',
  ),
  # The kernel files themselves, for the forms the library does not embed
  # (test_kernel_args.cpp: the FPGA form through its check shim).
  cpp_args : ['-DMRT_KERNEL_DIR="@0@"'.format(meson.project_source_root() / 'kernels')],
  dependencies : [catch_dep, mrt_core_dep, kernel_reference_dep, opencv, opencl],
  override_options : test_build_options)
test('kernels', test_kernels, env : test_env, timeout : 600, priority : 5)  # long: early
# Not a test: one arena64 frame's kernels, for their instruction budget
# (scripts/check-instruction-budget.sh counts inside PoCL's kernel functions).
bench_kernels = executable('bench_kernels', files('bench_kernels.cpp'),
  dependencies : [mrt_dep, tools_common_dep])
