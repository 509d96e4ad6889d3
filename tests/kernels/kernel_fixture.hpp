// Shared by the kernel tests: one PoCL runtime for the whole run (building
// the program takes a while), buffer upload/download and timed launches.
#pragma once

#include <CL/cl.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cl/cl_handles.hpp"
#include "cl/device_tuning.hpp"
#include "cl/kernel_sources.hpp"
#include "cl/runtime.hpp"
#include "cl/typed_kernel.hpp"
#include "decode/white_balance.hpp"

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

// The kernels built with one set of tuning values (work-group shapes, CHT
// tile); the launches of the tests follow it as the host code would.
struct Build {
  std::string name;
  cl_program program;
  cl::DeviceTuning tuning;
};

// The runtime's own build first, then the same source with the GPU shapes
// and with the prelude's defaults, so that every shape the kernels may meet
// is checked on this device too (tile edges, 2-D groups, group sizes).
inline const std::vector<Build> &builds() {
  static std::vector<cl::Program> owned;
  static const std::vector<Build> all = [] {
    std::vector<Build> b{{"runtime", runtime().program(), runtime().tuning()}};
    cl::DeviceTuning gpu;
    gpu.pixel_local_x = 32, gpu.pixel_local_y = 8, gpu.cht_tile_x = 32, gpu.cht_tile_y = 32;
    gpu.cht_local = 256, gpu.compact_local = 256, gpu.pixel_vec = 4, gpu.pixel_rows = 1;
    // 64 x 4 items of 8 x 2 pixels, 64 x 16 tiles, 256, 256: the prelude's values
    cl::DeviceTuning defaults;
    for (const auto &[name, t] :
         {std::make_pair("gpu-shapes", gpu), std::make_pair("defaults", defaults)}) {
      const char *src = kernels::kSource;
      size_t len = kernels::kSourceSize;
      cl_int err = CL_SUCCESS;
      cl::Program p(clCreateProgramWithSource(runtime().context(), 1, &src, &len, &err));
      cl::cl_check(err, "clCreateProgramWithSource");
      cl_device_id dev = runtime().device();
      std::string options = "-cl-std=CL1.2 " + cl::tuning_defines(t);
      cl::cl_check(clBuildProgram(p.get(), 1, &dev, options.c_str(), nullptr, nullptr),
                   "clBuildProgram");
      b.push_back({name, p.get(), t});
      owned.push_back(std::move(p));
    }
    return b;
  }();
  return all;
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

// A per-pixel kernel over w x h, in the build's pixel work-group shape (items
// of pixel_vec x pixel_rows pixels).
inline double launch_pixels(const cl::DeviceTuning &t, cl_kernel k, int w, int h) {
  size_t local[2] = {t.pixel_local_x, t.pixel_local_y};
  size_t global[2] = {cl::round_up(cl::pixel_items_x(t, static_cast<size_t>(w)), local[0]),
                      cl::round_up(cl::pixel_items_y(t, static_cast<size_t>(h)), local[1])};
  return launch(k, 2, global, local);
}

// Binds segment_colors' white balance arguments to wb's grid and gains
// table; the returned buffer must live as long as the binding is used.
inline cl::Buffer bind_white_balance(cl::TypedKernel<cl::SegmentColorsArg> &k, const decode::WhiteBalance &wb) {
  using A = cl::SegmentColorsArg;
  cl::Buffer table = upload(wb.packed());
  k.set(A::wb_gains, table);
  k.set(A::wb_cols, cl_int(wb.grid.cols));
  k.set(A::wb_rows, cl_int(wb.grid.rows));
  k.set(A::wb_region_width, cl_int(wb.grid.region_width));
  k.set(A::wb_region_height, cl_int(wb.grid.region_height));
  return table;
}

// Gains 1 everywhere, one region over a w x h frame.
inline decode::WhiteBalance no_white_balance(int w, int h) {
  decode::WhiteBalance wb;
  wb.grid = decode::make_region_grid(w, h, 1, 1);
  wb.gains.resize(1);
  return wb;
}

}  // namespace mrt::test
