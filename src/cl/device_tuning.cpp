#include "cl/device_tuning.hpp"

#include <sstream>
#include <string>

namespace mrt::cl {

DeviceTuning tuning_for_device(cl_device_id device) {
  DeviceTuning t;
  cl_device_type type = 0;
  clGetDeviceInfo(device, CL_DEVICE_TYPE, sizeof(type), &type, nullptr);
  if (type & CL_DEVICE_TYPE_GPU) {
    // GPUs: a 2-D 32x8 group reads whole cache lines per row and fills a warp
    // or wavefront per row pair.
    t.pixel_local_x = 32;
    t.pixel_local_y = 8;
    t.cht_tile_x = 32;
    t.cht_tile_y = 32;
    t.cht_local = 256;
    t.compact_local = 256;
  } else if (type & CL_DEVICE_TYPE_CPU) {
    // PoCL and other CPU drivers: a work-group is one thread's chunk and its
    // work-items become SIMD lanes, so wide rows amortise the group overhead.
    t.pixel_local_x = 256;
    t.pixel_local_y = 1;
    t.cht_tile_x = 64;
    t.cht_tile_y = 32;
    t.cht_local = 256;
    t.compact_local = 1024;
  }
  return t;
}

std::string tuning_defines(const DeviceTuning &t) {
  std::ostringstream o;
  o << "-DMRT_PIXEL_LX=" << t.pixel_local_x << " -DMRT_PIXEL_LY=" << t.pixel_local_y
    << " -DMRT_CHT_TILE_X=" << t.cht_tile_x << " -DMRT_CHT_TILE_Y=" << t.cht_tile_y
    << " -DMRT_CHT_LOCAL=" << t.cht_local << " -DMRT_COMPACT_LOCAL=" << t.compact_local;
  return o.str();
}

}  // namespace mrt::cl
