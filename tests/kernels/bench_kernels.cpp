// The device stages of one arena64 frame through the C API, once: a driver
// for scripts/check-instruction-budget.sh, which runs it under callgrind
// counting only inside PoCL's kernel functions (_pocl_kernel_*), so the
// count is each kernel's own work, whatever the load or PoCL's thread count.
// Not a test. No warm-up: PoCL compiles (or loads from its cache) each
// kernel at its first launch, outside the kernel functions, and a warm-up
// launch would be counted as a second frame.
//   bench_kernels FRAME.pgm [RADIUS_PX]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "pgm_io.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: bench_kernels FRAME.pgm [RADIUS_PX]\n");
    return 2;
  }
  mrt::tools::GrayImage frame;
  std::string error;
  if (!mrt::tools::read_pgm(argv[1], frame, error)) {
    std::fprintf(stderr, "bench_kernels: %s\n", error.c_str());
    return 1;
  }
  mrt_params params;
  mrt_params_default(&params);
  params.width = frame.width;
  params.height = frame.height;
  params.stride = frame.width;
  if (argc == 3) params.radius_px = static_cast<float>(std::atof(argv[2]));
  const char* device = std::getenv("MRT_DEVICE");
  mrt_context* ctx = nullptr;
  mrt_tracker* tracker = nullptr;
  if (mrt_context_create(device ? device : "pocl", &ctx) != MRT_SUCCESS ||
      mrt_tracker_create(ctx, &params, &tracker) != MRT_SUCCESS) {
    std::fprintf(stderr, "bench_kernels: %s\n", mrt_last_error());
    mrt_context_destroy(ctx);
    return 1;
  }
  std::vector<mrt_pose> poses(1024);
  size_t count = 0;
  const mrt_status status = mrt_track_frame(tracker, frame.pixels.data(), frame.pixels.size(), poses.data(),
                                            poses.size(), &count, nullptr);
  if (status != MRT_SUCCESS) std::fprintf(stderr, "bench_kernels: %s\n", mrt_last_error());
  else std::printf("bench_kernels: %zu robots\n", count);
  mrt_tracker_destroy(tracker);
  mrt_context_destroy(ctx);
  return status == MRT_SUCCESS ? 0 : 1;
}
