// One OpenCL device ready for work: its context, an in-order profiling queue
// and the mrt program for it: built from the embedded kernel sources (through
// the on-disk program cache, cl/program_cache.hpp), or loaded from a program
// binary that mrt-clc wrote (cl/program_binary.hpp).
#pragma once

#include <CL/cl.h>

#include <memory>
#include <mutex>
#include <string>

#include "cl/cl_handles.hpp"
#include "cl/device_tuning.hpp"

namespace mrt::cl {

class Runtime {
 public:
  // spec as documented for mrt_context_create (NULL/"" -> $MRT_DEVICE, else
  // first GPU, else first device). Throws DeviceNotFound (with the list of
  // what was found) or ClError; ClError(CL_INVALID_BINARY) names why a
  // program binary does not fit. extra_options are appended to the build
  // options (more -D values, e.g. the streaming form's sizes). A binary must
  // have been built with the options this library uses for its device, plus
  // any extra ones it names in its record (or exactly extra_options, if
  // given).
  static std::unique_ptr<Runtime> create(const char *spec, const std::string &extra_options = "");
  // A runtime on the caller's OpenCL objects (mrt_context_create_from_cl):
  // `context` and `device` retained (released with the runtime), the
  // program built for `device` in `context` as create() builds it (program
  // cache included). With a `queue` (retained too), every queue make_queue
  // hands out is that one, so trackers enqueue their work on the caller's
  // queue; without, they make their own. The caller has checked that the
  // device is one of the context's and the queue is the pair's and in order.
  static std::unique_ptr<Runtime> adopt(cl_context context, cl_device_id device, cl_command_queue queue);

  // The options the library builds with for a device of this tuning:
  // "-cl-std=CL1.2 <tuning -D values>[ extra]".
  static std::string program_options(const DeviceTuning &tuning, const std::string &extra = "");

  enum class Origin { Source, Cache, Binary };
  // Where the program came from: a source build, the program cache, or the
  // binary the spec named.
  Origin program_origin() const { return origin_; }
  const std::string &build_options() const { return options_; }
  // The program binary the spec named; empty for a source or cache build.
  const std::string &binary_path() const { return binary_path_; }

  cl_context context() const { return context_.get(); }
  cl_device_id device() const { return device_; }
  // A queue with CL_QUEUE_PROFILING_ENABLE, in order.
  cl_command_queue queue() const { return queue_.get(); }
  cl_program program() const { return program_.get(); }
  const DeviceTuning &tuning() const { return tuning_; }
  // "platform / device"
  const std::string &device_name() const { return device_name_; }
  // True where the device shares host memory (CPU, integrated GPU).
  bool unified_memory() const { return unified_memory_; }
  // New in-order profiling queue on this device (one per tracker), or,
  // on a runtime adopted with the caller's queue, that queue (retained).
  Queue make_queue() const;
  // True when trackers enqueue on the caller's queue (adopt with a queue).
  bool uses_callers_queue() const { return callers_queue_; }
  // Held by a tracker while it runs a frame through the device's one
  // streaming pipeline (the autorun kernels and channels of an FPGA
  // program), which trackers of this context share.
  std::mutex &stream_pipeline_mutex() const { return stream_pipeline_mutex_; }

 private:
  Runtime() = default;
  cl_device_id device_ = nullptr;
  Context context_;
  Queue queue_;
  Program program_;
  DeviceTuning tuning_;
  std::string device_name_;
  bool unified_memory_ = false;
  Origin origin_ = Origin::Source;
  std::string options_;
  std::string binary_path_;
  mutable std::mutex stream_pipeline_mutex_;
  bool callers_queue_ = false;
  // Fills device_name_, unified_memory_, tuning_ and options_ for device_.
  void describe_device(const std::string &platform_name, const std::string &device_name,
                       const std::string &extra_options);
  // The program from the program cache, else built from source (and cached).
  void build_program();
};

class DeviceNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BuildFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file the caller named (a program binary) that does not exist or cannot
// be read: MRT_IO_ERROR at the C boundary, not a device that was not found.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The program binary a device spec names, or "" for a device spec: only
// "binary:FILE" or a path with a '/' in it is a file, so that "pocl" or
// "gpu" stay devices whatever files the working directory holds.
std::string binary_path_of_spec(const std::string &spec);

}  // namespace mrt::cl
