// The argument enums of src/cl/kernel_args.hpp against the kernels they
// mirror: every form of the program is built with -cl-kernel-arg-info (here
// only: the tracker's own builds keep their options) and, for every kernel it
// holds, the enum's names and count must be the kernel's parameter names
// (clGetKernelArgInfo(CL_KERNEL_ARG_NAME)) and count, in order; every kernel
// of a form must have its enum and every enum of a form its kernel. Also:
// cl::TypedKernel takes only its own kernel's enum, and a failing bind names
// the kernel and the argument.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cl/build_log.hpp"
#include "kernel_fixture.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

// Whether TypedKernel K binds an argument named by an Arg value.
template <typename K, typename Arg, typename = void>
struct binds : std::false_type {};
template <typename K, typename Arg>
struct binds<K, Arg, std::void_t<decltype(std::declval<K &>().set(std::declval<Arg>(), cl_int(0)))>>
    : std::true_type {};

using SegmentKernel = cl::TypedKernel<cl::SegmentColorsArg>;
static_assert(binds<SegmentKernel, cl::SegmentColorsArg>::value);
static_assert(!binds<SegmentKernel, cl::SobelEdgesArg>::value, "another kernel's argument");
static_assert(!binds<SegmentKernel, cl_uint>::value, "a bare position");
static_assert(!binds<cl::TypedKernel<cl::StreamReadEmulatedArg>, cl::StreamReadChannelsArg>::value,
              "the other form's arguments of the same kernel");

// What an enum says of its kernel's parameters.
struct ArgList {
  std::string kernel;
  std::string enum_name;  // "" for a kernel that takes no arguments
  std::vector<std::string> names;
};

template <typename Arg>
ArgList arg_list() {
  ArgList a{cl::KernelArgs<Arg>::kernel, cl::KernelArgs<Arg>::enum_name, {}};
  for (cl_uint i = 0; i < cl::arg_count<Arg>(); ++i) a.names.emplace_back(cl::arg_name(Arg(i)));
  return a;
}

// The channel form's autorun stages, which the host never launches.
ArgList no_arguments(const char *kernel) { return {kernel, "", {}}; }

// One form of the program: how to build it, and its kernels' argument lists.
struct ProgramForm {
  std::string name;
  std::string source;
  std::string options;  // besides -cl-kernel-arg-info
  std::vector<ArgList> kernels;
};

std::string read_file(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<ArgList> ndrange_kernels() {
  return {arg_list<cl::SegmentColorsArg>(), arg_list<cl::DebayerRgbArg>(), arg_list<cl::SobelEdgesArg>(),
          arg_list<cl::CswVotesArg>(),      arg_list<cl::ChtVotesArg>(),   arg_list<cl::CompactCandidatesArg>()};
}

std::vector<ProgramForm> program_forms() {
  const std::string library(kernels::kSource, kernels::kSourceSize);
  const cl::DeviceTuning &t = runtime().tuning();

  ProgramForm ndrange{"NDRange form", library, cl::Runtime::program_options(t), ndrange_kernels()};

  ProgramForm emulated{"streaming form, emulated", library,
                       cl::Runtime::program_options(t, "-DMRT_STREAM_EMULATE=1"), ndrange_kernels()};
  for (ArgList a : {arg_list<cl::StreamReadEmulatedArg>(), arg_list<cl::StreamSegmentArg>(),
                    arg_list<cl::StreamSobelArg>(), arg_list<cl::StreamCswArg>(),
                    arg_list<cl::StreamWriteEmulatedArg>()})
    emulated.kernels.push_back(std::move(a));

  // Only aoc knows the channels: the check shim stands in for
  // stream_channels.cl, as in scripts/check-kernels.sh.
  const std::string dir = MRT_KERNEL_DIR;
  ProgramForm channels{
      "streaming form, channels (FPGA, through kernels/check/fpga_channel_shim.cl)",
      read_file(dir + "/prelude.cl") + read_file(dir + "/check/fpga_channel_shim.cl") +
          read_file(dir + "/stream_pipeline.cl"),
      cl::Runtime::program_options(t, "-DINTELFPGA_CL=202010"),
      {arg_list<cl::StreamReadChannelsArg>(), no_arguments("stream_segment"), no_arguments("stream_sobel"),
       no_arguments("stream_csw"), arg_list<cl::StreamWriteChannelsArg>()}};
  return {ndrange, emulated, channels};
}

cl::Program build_with_arg_info(const ProgramForm &form) {
  const char *src = form.source.c_str();
  const size_t len = form.source.size();
  cl_int err = CL_SUCCESS;
  cl::Program p(clCreateProgramWithSource(runtime().context(), 1, &src, &len, &err));
  cl::cl_check(err, "clCreateProgramWithSource");
  cl_device_id dev = runtime().device();
  const std::string options = form.options + " -cl-kernel-arg-info";
  err = clBuildProgram(p.get(), 1, &dev, options.c_str(), nullptr, nullptr);
  if (err != CL_SUCCESS) FAIL("building the " << form.name << " failed:\n" << cl::build_log(p.get(), dev));
  return p;
}

std::vector<std::string> kernel_names(cl_program program) {
  size_t len = 0;
  cl::cl_check(clGetProgramInfo(program, CL_PROGRAM_KERNEL_NAMES, 0, nullptr, &len), "CL_PROGRAM_KERNEL_NAMES");
  std::string all(len, '\0');
  cl::cl_check(clGetProgramInfo(program, CL_PROGRAM_KERNEL_NAMES, len, all.data(), nullptr),
               "CL_PROGRAM_KERNEL_NAMES");
  all.resize(all.find('\0') == std::string::npos ? all.size() : all.find('\0'));
  std::vector<std::string> names;
  std::istringstream in(all);
  for (std::string name; std::getline(in, name, ';');) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

// A parameter's name as the source spells it. PoCL's headers rename the
// OpenCL builtins by macro (_builtin_renames.h: "#define step _cl_step"), so
// a parameter named as a builtin (segment_colors' step) reaches the compiler,
// and the argument info, as _cl_<name>.
std::string source_name(const std::string &compiled) {
  const std::string renamed = "_cl_";
  return compiled.compare(0, renamed.size(), renamed) == 0 ? compiled.substr(renamed.size()) : compiled;
}

// The kernel's parameter names, in order, as the source spells them.
std::vector<std::string> parameter_names(cl_kernel k) {
  cl_uint n = 0;
  cl::cl_check(clGetKernelInfo(k, CL_KERNEL_NUM_ARGS, sizeof(n), &n, nullptr), "CL_KERNEL_NUM_ARGS");
  std::vector<std::string> names;
  for (cl_uint i = 0; i < n; ++i) {
    size_t len = 0;
    cl::cl_check(clGetKernelArgInfo(k, i, CL_KERNEL_ARG_NAME, 0, nullptr, &len), "CL_KERNEL_ARG_NAME");
    std::string name(len, '\0');
    cl::cl_check(clGetKernelArgInfo(k, i, CL_KERNEL_ARG_NAME, len, name.data(), nullptr), "CL_KERNEL_ARG_NAME");
    name.resize(name.find('\0') == std::string::npos ? name.size() : name.find('\0'));
    names.push_back(source_name(name));
  }
  return names;
}

void check_arguments(cl_program program, const ArgList &want) {
  cl::Kernel k = cl::make_kernel(program, want.kernel.c_str());
  const std::vector<std::string> got = parameter_names(k.get());
  const std::string owner = want.enum_name.empty() ? "the test (no arguments)" : "cl::" + want.enum_name;
  if (got.size() != want.names.size())
    FAIL_CHECK(want.kernel << " takes " << got.size() << " arguments, " << owner << " names " << want.names.size());
  for (size_t i = 0; i < std::max(got.size(), want.names.size()); ++i) {
    const std::string kernel_says = i < got.size() ? got[i] : "(none)";
    const std::string enum_says = i < want.names.size() ? want.names[i] : "(none)";
    if (kernel_says != enum_says)
      FAIL_CHECK(want.kernel << " argument " << i << " is '" << kernel_says << "' in the kernel but '" << enum_says
                             << "' in " << owner);
  }
}

}  // namespace

TEST_CASE("every kernel's argument enum names the kernel's parameters, in order", "[kernels][args]") {
  for (const ProgramForm &form : program_forms()) {
    DYNAMIC_SECTION(form.name) {
      const cl::Program program = build_with_arg_info(form);
      std::vector<std::string> want;
      for (const ArgList &a : form.kernels) want.push_back(a.kernel);
      std::sort(want.begin(), want.end());
      const std::vector<std::string> held = kernel_names(program.get());
      {
        // A kernel without an enum, or an enum without its kernel.
        INFO("the program's kernels, then the enums' kernels");
        CHECK(held == want);
      }
      for (const ArgList &a : form.kernels)
        if (std::binary_search(held.begin(), held.end(), a.kernel)) check_arguments(program.get(), a);
    }
  }
}

TEST_CASE("a failing argument bind names the kernel and the argument", "[kernels][args]") {
  cl::TypedKernel<cl::SegmentColorsArg> k(runtime().program());
  try {
    k.set(cl::SegmentColorsArg::stride, cl_uchar(1));  // an int argument: the wrong size
    FAIL("clSetKernelArg took a 1-byte value for an int argument");
  } catch (const cl::ClError &e) {
    CHECK(e.code() == CL_INVALID_ARG_SIZE);
    CHECK_THAT(e.what(), Catch::Contains("segment_colors") && Catch::Contains("stride"));
  }
}
