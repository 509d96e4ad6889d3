// Tuning values of the kernels, chosen per device in this one place and handed
// to the kernels as -D defines (CLBlast's way). Kernels never hard-code them.
#pragma once

#include <CL/cl.h>

#include <string>

namespace mrt::cl {

struct DeviceTuning {
  // 2-D work-group shape of the per-pixel kernels (segment, sobel, csw).
  size_t pixel_local_x = 64;
  size_t pixel_local_y = 4;
  // Accumulator tile of one CHT work-group (in detection-grid pixels) and its
  // work-group size.
  size_t cht_tile_x = 64;
  size_t cht_tile_y = 16;
  size_t cht_local = 256;
  // Work-group size of candidate compaction (items scanned per group).
  size_t compact_local = 256;
};

// The tuning for a device (by type, vendor and name).
DeviceTuning tuning_for_device(cl_device_id device);

// "-DMRT_PIXEL_LX=64 -DMRT_PIXEL_LY=4 ..." for clBuildProgram.
std::string tuning_defines(const DeviceTuning &t);

}  // namespace mrt::cl
