// One OpenCL device ready for work: its context, an in-order profiling queue
// and the mrt program built for it (from the embedded kernel sources).
#pragma once

#include <CL/cl.h>

#include <memory>
#include <string>

#include "cl/cl_handles.hpp"
#include "cl/device_tuning.hpp"

namespace mrt::cl {

class Runtime {
 public:
  // spec as documented for mrt_context_create (NULL/"" -> $MRT_DEVICE, else
  // first GPU, else first device). Throws DeviceNotFound (with the list of
  // what was found) or ClError.
  static std::unique_ptr<Runtime> create(const char *spec);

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
  // New in-order profiling queue on this device (one per tracker).
  Queue make_queue() const;

 private:
  Runtime() = default;
  cl_device_id device_ = nullptr;
  Context context_;
  Queue queue_;
  Program program_;
  DeviceTuning tuning_;
  std::string device_name_;
  bool unified_memory_ = false;
};

class DeviceNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BuildFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mrt::cl
