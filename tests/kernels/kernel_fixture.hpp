// Shared by the kernel tests: one PoCL runtime for the whole run (building
// the program takes a while), buffer upload/download and timed launches.
#pragma once

#include <CL/cl.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cl/cl_handles.hpp"
#include "cl/runtime.hpp"

namespace mrt::test {

// The runtime of device "pocl", or the first CPU device where PoCL is absent.
inline cl::Runtime &runtime() {
  static std::unique_ptr<cl::Runtime> rt = [] {
    try {
      return cl::Runtime::create("pocl");
    } catch (const cl::DeviceNotFound &) {
      return cl::Runtime::create("cpu");
    }
  }();
  return *rt;
}

template <typename T>
cl::Buffer upload(const std::vector<T> &data) {
  cl::Buffer b = cl::make_buffer(runtime().context(), CL_MEM_READ_WRITE, data.size() * sizeof(T));
  if (!data.empty())
    cl::cl_check(clEnqueueWriteBuffer(runtime().queue(), b.get(), CL_TRUE, 0,
                                      data.size() * sizeof(T), data.data(), 0, nullptr, nullptr),
                 "clEnqueueWriteBuffer");
  return b;
}

// A device buffer of n elements, every byte set to fill so that tests can
// tell untouched elements from written ones.
template <typename T>
cl::Buffer filled_buffer(size_t n, uint8_t fill = 0xA5) {
  std::vector<uint8_t> bytes(n * sizeof(T), fill);
  return upload(bytes);
}

template <typename T>
std::vector<T> download(const cl::Buffer &b, size_t n) {
  std::vector<T> out(n);
  if (n)
    cl::cl_check(clEnqueueReadBuffer(runtime().queue(), b.get(), CL_TRUE, 0, n * sizeof(T),
                                     out.data(), 0, nullptr, nullptr),
                 "clEnqueueReadBuffer");
  return out;
}

// Runs a 1-D or 2-D launch, waits for it and returns its device time in ms
// (from the profiling queue).
inline double launch(cl_kernel k, cl_uint dims, const size_t *global, const size_t *local) {
  cl::Event ev;
  cl::cl_check(clEnqueueNDRangeKernel(runtime().queue(), k, dims, nullptr, global, local, 0,
                                      nullptr, ev.out()),
               "clEnqueueNDRangeKernel");
  cl_event e = ev.get();
  cl::cl_check(clWaitForEvents(1, &e), "clWaitForEvents");
  cl_ulong t0 = 0, t1 = 0;
  clGetEventProfilingInfo(ev.get(), CL_PROFILING_COMMAND_START, sizeof(t0), &t0, nullptr);
  clGetEventProfilingInfo(ev.get(), CL_PROFILING_COMMAND_END, sizeof(t1), &t1, nullptr);
  return (t1 - t0) * 1e-6;
}

// A per-pixel kernel over w x h, in the runtime's pixel work-group shape.
inline double launch_pixels(cl_kernel k, int w, int h) {
  const cl::DeviceTuning &t = runtime().tuning();
  size_t local[2] = {t.pixel_local_x, t.pixel_local_y};
  size_t global[2] = {cl::round_up(static_cast<size_t>(w), local[0]),
                      cl::round_up(static_cast<size_t>(h), local[1])};
  return launch(k, 2, global, local);
}

}  // namespace mrt::test
