// Move-only owners of OpenCL objects, so that no early return or exception
// leaks a buffer, kernel or event.
#pragma once

#include <CL/cl.h>

#include <utility>

#include "cl/cl_check.hpp"

namespace mrt::cl {

template <typename T, cl_int (*Release)(T)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(T h) : h_(h) {}
  ~Handle() { reset(); }
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  Handle(Handle &&o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Handle &operator=(Handle &&o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, nullptr);
    }
    return *this;
  }
  void reset(T h = nullptr) {
    if (h_) Release(h_);
    h_ = h;
  }
  T get() const { return h_; }
  T *out() {  // for APIs that write a new handle (clEnqueue* events)
    reset();
    return &h_;
  }
  explicit operator bool() const { return h_ != nullptr; }

 private:
  T h_ = nullptr;
};

using Context = Handle<cl_context, clReleaseContext>;
using Queue = Handle<cl_command_queue, clReleaseCommandQueue>;
using Program = Handle<cl_program, clReleaseProgram>;
using Kernel = Handle<cl_kernel, clReleaseKernel>;
using Buffer = Handle<cl_mem, clReleaseMemObject>;
using Event = Handle<cl_event, clReleaseEvent>;

inline Buffer make_buffer(cl_context ctx, cl_mem_flags flags, size_t bytes, void *host = nullptr) {
  cl_int err = CL_SUCCESS;
  cl_mem m = clCreateBuffer(ctx, flags, bytes ? bytes : 1, host, &err);
  cl_check(err, "clCreateBuffer");
  return Buffer(m);
}

inline Kernel make_kernel(cl_program program, const char *name) {
  cl_int err = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program, name, &err);
  cl_check(err, (std::string("clCreateKernel ") + name).c_str());
  return Kernel(k);
}

inline size_t round_up(size_t n, size_t m) { return (n + m - 1) / m * m; }

// Device time of a finished command from its profiling events, in ms; 0
// for an empty event or a queue without profiling.
inline double event_ms(const Event &ev) {
  if (!ev) return 0.0;
  cl_ulong t0 = 0, t1 = 0;
  if (clGetEventProfilingInfo(ev.get(), CL_PROFILING_COMMAND_START, sizeof(t0), &t0, nullptr) != CL_SUCCESS ||
      clGetEventProfilingInfo(ev.get(), CL_PROFILING_COMMAND_END, sizeof(t1), &t1, nullptr) != CL_SUCCESS)
    return 0.0;
  return t1 > t0 ? (t1 - t0) * 1e-6 : 0.0;
}

}  // namespace mrt::cl
