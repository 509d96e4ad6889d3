#include "cl/runtime.hpp"
#include "cl/build_log.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "cl/device_select.hpp"
#include "cl/kernel_sources.hpp"
#include "cl/program_binary.hpp"
#include "cl/program_cache.hpp"

namespace mrt::cl {

namespace {

// Throws FileError, naming the file, unless `path` is a regular file.
void require_regular_file(const std::string &path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw FileError("program binary '" + path + "': " + std::strerror(errno) +
                    " (a device spec with a '/' or 'binary:' names a program binary file)");
  if (!S_ISREG(st.st_mode)) throw FileError("program binary '" + path + "' is not a regular file");
}

Program program_from_source(cl_context ctx, cl_device_id device, const std::string &options) {
  const char *src = kernels::kSource;
  size_t len = kernels::kSourceSize;
  cl_int err = CL_SUCCESS;
  Program p(clCreateProgramWithSource(ctx, 1, &src, &len, &err));
  cl_check(err, "clCreateProgramWithSource");
  err = clBuildProgram(p.get(), 1, &device, options.c_str(), nullptr, nullptr);
  if (err == CL_BUILD_PROGRAM_FAILURE)
    throw BuildFailure("building the mrt kernels failed (options: " + options + "):\n" + build_log(p.get(), device));
  cl_check(err, "clBuildProgram");
  return p;
}

ClError invalid_binary(const std::string &path, const std::string &why) {
  return ClError(CL_INVALID_BINARY, "program binary '" + path + "' refused: " + why);
}

// The binary at `path` with its record; the device is the one the record
// names (a binary runs nowhere else).
struct LoadedBinary {
  std::vector<unsigned char> bytes;
  BinaryRecord record;
  DeviceEntry entry;
};

LoadedBinary read_binary(const std::string &path) {
  LoadedBinary b;
  require_regular_file(path);
  if (!read_file(path, b.bytes)) throw FileError("program binary '" + path + "' could not be read");
  if (b.bytes.empty()) throw invalid_binary(path, "empty");
  std::vector<unsigned char> meta;
  if (!read_file(record_path(path), meta))
    throw invalid_binary(path, "no record '" + record_path(path) +
                                   "' beside it: write binaries with mrt-clc (an .aocx made by aoc gets its "
                                   "record from mrt-clc --record)");
  b.record = parse_record(std::string(meta.begin(), meta.end()), record_path(path));
  const std::vector<DeviceEntry> all = list_devices();
  for (const DeviceEntry &e : all)
    if (e.platform_name == b.record.identity.platform && e.device_name == b.record.identity.device) {
      b.entry = e;
      return b;
    }
  std::string found = describe_devices(all);
  while (!found.empty() && found.back() == '\n') found.pop_back();
  throw invalid_binary(path, "it was built for '" + b.record.identity.platform + " / " +
                                 b.record.identity.device + "', which is not among the devices here:\n" + found);
}

}  // namespace

std::string binary_path_of_spec(const std::string &spec) {
  static const std::string kPrefix = "binary:";
  if (spec.compare(0, kPrefix.size(), kPrefix) == 0) return spec.substr(kPrefix.size());
  return spec.find('/') != std::string::npos ? spec : std::string();
}

std::string Runtime::program_options(const DeviceTuning &tuning, const std::string &extra) {
  std::string o = "-cl-std=CL1.2 " + tuning_defines(tuning);
  if (!extra.empty()) o += " " + extra;
  return o;
}

Queue Runtime::make_queue() const {
  if (callers_queue_) {
    cl_check(clRetainCommandQueue(queue_.get()), "clRetainCommandQueue");
    return Queue(queue_.get());
  }
  cl_int err = CL_SUCCESS;
  Queue q(clCreateCommandQueue(context_.get(), device_, CL_QUEUE_PROFILING_ENABLE, &err));
  cl_check(err, "clCreateCommandQueue");
  return q;
}

std::unique_ptr<Runtime> Runtime::create(const char *spec_in, const std::string &extra_options) {
  std::string spec = spec_in ? spec_in : "";
  if (spec.empty()) {
    const char *env = std::getenv("MRT_DEVICE");
    if (env) spec = env;
  }
  const std::string binary_path = binary_path_of_spec(spec);
  const bool binary = !binary_path.empty() || spec == "binary:";
  if (binary && binary_path.empty()) throw FileError("device spec 'binary:' names no file");
  if (binary) spec = binary_path;
  LoadedBinary bin;
  DeviceEntry entry;
  if (binary) {
    bin = read_binary(spec);
    entry = bin.entry;
  } else {
    entry = select_device(spec);
  }

  std::unique_ptr<Runtime> rt(new Runtime());
  rt->device_ = entry.device;
  rt->describe_device(entry.platform_name, entry.device_name, extra_options);
  const DeviceIdentity identity = identity_of(entry.device);

  if (binary) {
    const std::string why = record_mismatch(bin.record, identity, fnv1a64(bin.bytes.data(), bin.bytes.size()));
    if (!why.empty()) throw invalid_binary(spec, why);
    // The pipeline launches with this library's tuning for the device, so
    // the kernels' reqd_work_group_size must have been built from it too.
    const std::string &o = bin.record.options;
    const bool fits = extra_options.empty()
                          ? (o == rt->options_ || o.compare(0, rt->options_.size() + 1, rt->options_ + " ") == 0)
                          : o == rt->options_;
    if (!fits)
      throw invalid_binary(spec, "it was built with options '" + o + "', this library builds with '" +
                                     rt->options_ + "' for this device: rebuild it with mrt-clc");
    rt->options_ = o;
  }

  cl_context_properties props[] = {CL_CONTEXT_PLATFORM,
                                   reinterpret_cast<cl_context_properties>(entry.platform), 0};
  cl_int err = CL_SUCCESS;
  rt->context_ = Context(clCreateContext(props, 1, &entry.device, nullptr, nullptr, &err));
  cl_check(err, "clCreateContext");
  rt->queue_ = rt->make_queue();

  if (binary) {
    rt->program_ = program_from_binary(rt->context(), rt->device_, bin.bytes, rt->options_,
                                       "program binary '" + spec + "'");
    rt->origin_ = Origin::Binary;
    rt->binary_path_ = spec;
    return rt;
  }
  rt->build_program();
  return rt;
}

void Runtime::describe_device(const std::string &platform_name, const std::string &device_name,
                              const std::string &extra_options) {
  device_name_ = platform_name + " / " + device_name;
  cl_bool unified = CL_FALSE;
  clGetDeviceInfo(device_, CL_DEVICE_HOST_UNIFIED_MEMORY, sizeof(unified), &unified, nullptr);
  unified_memory_ = unified == CL_TRUE;
  tuning_ = tuning_for_device(device_);
  options_ = program_options(tuning_, extra_options);
}

void Runtime::build_program() {
  const DeviceIdentity identity = identity_of(device_);
  const ProgramCache cache = ProgramCache::from_environment();
  program_ = cache.load(context(), device_, identity, options_);
  if (program_) {
    origin_ = Origin::Cache;
  } else {
    program_ = program_from_source(context(), device_, options_);
    origin_ = Origin::Source;
    cache.store(program_.get(), identity, options_);
  }
}

std::unique_ptr<Runtime> Runtime::adopt(cl_context context, cl_device_id device, cl_command_queue queue) {
  std::unique_ptr<Runtime> rt(new Runtime());
  cl_check(clRetainContext(context), "clRetainContext");
  rt->context_ = Context(context);
  if (queue) {
    cl_check(clRetainCommandQueue(queue), "clRetainCommandQueue");
    rt->queue_ = Queue(queue);
    rt->callers_queue_ = true;
  }
  rt->device_ = device;
  cl_platform_id platform = nullptr;
  cl_check(clGetDeviceInfo(device, CL_DEVICE_PLATFORM, sizeof(platform), &platform, nullptr),
           "clGetDeviceInfo(CL_DEVICE_PLATFORM)");
  rt->describe_device(platform_info_string(platform, CL_PLATFORM_NAME), device_info_string(device, CL_DEVICE_NAME),
                      "");
  if (!queue) rt->queue_ = rt->make_queue();
  rt->build_program();
  return rt;
}

}  // namespace mrt::cl
