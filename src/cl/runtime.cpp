#include "cl/runtime.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <vector>

#include "cl/device_select.hpp"
#include "cl/kernel_sources.hpp"

namespace mrt::cl {

namespace {

bool is_regular_file(const std::string &path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string build_log(cl_program program, cl_device_id device) {
  size_t n = 0;
  clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n);
  std::string log(n, '\0');
  if (n) clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, n, log.data(), nullptr);
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

void build(cl_program program, cl_device_id device, const std::string &options) {
  cl_int err = clBuildProgram(program, 1, &device, options.c_str(), nullptr, nullptr);
  if (err == CL_BUILD_PROGRAM_FAILURE || err == CL_INVALID_BINARY)
    throw BuildFailure("building the mrt kernels failed (options: " + options + "):\n" +
                       build_log(program, device));
  cl_check(err, "clBuildProgram");
}

Program program_from_source(cl_context ctx, cl_device_id device, const std::string &options) {
  const char *src = kernels::kSource;
  size_t len = kernels::kSourceSize;
  cl_int err = CL_SUCCESS;
  Program p(clCreateProgramWithSource(ctx, 1, &src, &len, &err));
  cl_check(err, "clCreateProgramWithSource");
  build(p.get(), device, options);
  return p;
}

Program program_from_binary(cl_context ctx, cl_device_id device, const std::string &path,
                            const std::string &options) {
  std::ifstream f(path, std::ios::binary);
  std::vector<unsigned char> bin((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bin.empty()) throw ClError(CL_INVALID_BINARY, "program binary '" + path + "' is empty or unreadable");
  const unsigned char *data = bin.data();
  size_t len = bin.size();
  cl_int status = CL_SUCCESS, err = CL_SUCCESS;
  Program p(clCreateProgramWithBinary(ctx, 1, &device, &len, &data, &status, &err));
  if (err == CL_SUCCESS) err = status;
  cl_check(err, ("loading program binary '" + path + "'").c_str());
  build(p.get(), device, options);
  return p;
}

}  // namespace

Queue Runtime::make_queue() const {
  cl_int err = CL_SUCCESS;
  Queue q(clCreateCommandQueue(context_.get(), device_, CL_QUEUE_PROFILING_ENABLE, &err));
  cl_check(err, "clCreateCommandQueue");
  return q;
}

std::unique_ptr<Runtime> Runtime::create(const char *spec_in) {
  std::string spec = spec_in ? spec_in : "";
  if (spec.empty()) {
    const char *env = std::getenv("MRT_DEVICE");
    if (env) spec = env;
  }
  const bool binary = is_regular_file(spec);
  // A program binary runs on the device it was built for: the first
  // accelerator (an FPGA board) if there is one, else the default device.
  DeviceEntry entry;
  if (binary) {
    try {
      entry = select_device("accelerator");
    } catch (const DeviceNotFound &) {
      entry = select_device("");
    }
  } else {
    entry = select_device(spec);
  }

  std::unique_ptr<Runtime> rt(new Runtime());
  rt->device_ = entry.device;
  rt->device_name_ = entry.platform_name + " / " + entry.device_name;
  cl_bool unified = CL_FALSE;
  clGetDeviceInfo(entry.device, CL_DEVICE_HOST_UNIFIED_MEMORY, sizeof(unified), &unified, nullptr);
  rt->unified_memory_ = unified == CL_TRUE;
  cl_context_properties props[] = {CL_CONTEXT_PLATFORM,
                                   reinterpret_cast<cl_context_properties>(entry.platform), 0};
  cl_int err = CL_SUCCESS;
  rt->context_ = Context(clCreateContext(props, 1, &entry.device, nullptr, nullptr, &err));
  cl_check(err, "clCreateContext");
  rt->queue_ = rt->make_queue();
  rt->tuning_ = tuning_for_device(entry.device);
  const std::string options = "-cl-std=CL1.2 " + tuning_defines(rt->tuning_);
  rt->program_ = binary ? program_from_binary(rt->context(), rt->device_, spec, options)
                        : program_from_source(rt->context(), rt->device_, options);
  return rt;
}

}  // namespace mrt::cl
