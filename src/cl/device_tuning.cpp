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
    t.pixel_vec = 4;
    t.pixel_rows = 1;
    t.cht_tile_x = 32;
    t.cht_tile_y = 32;
    t.cht_local = 256;
    t.compact_local = 256;
  } else if (type & CL_DEVICE_TYPE_CPU) {
    // PoCL and other CPU drivers: a work-group is one thread's chunk; the
    // per-pixel kernels are SIMD within each item (16 pixels of a row in one
    // 128-bit byte vector), and 8 rows per item share the item's fixed costs
    // (circle offset decoding, the Sobel row window). A group covers 512 x 8
    // pixels.
    t.pixel_local_x = 32;
    t.pixel_local_y = 1;
    t.pixel_vec = 16;
    t.pixel_rows = 8;
    t.unaligned_vectors = true;
    t.block_maps = true;
    t.serial_scan = true;
    t.cht_tile_x = 64;
    t.cht_tile_y = 32;
    t.cht_local = 256;
    // Compaction items scan 16 runs of 16 scores: 64 items keep the scan
    // short, 16 K pixels per group amortise it.
    t.compact_local = 64;
    t.compact_item_pixels = 256;
  }
  return t;
}

std::string tuning_defines(const DeviceTuning &t) {
  std::ostringstream o;
  o << "-DMRT_PIXEL_LX=" << t.pixel_local_x << " -DMRT_PIXEL_LY=" << t.pixel_local_y
    << " -DMRT_PIXEL_VEC=" << t.pixel_vec << " -DMRT_PIXEL_ROWS=" << t.pixel_rows
    << " -DMRT_UNALIGNED_VECTORS=" << (t.unaligned_vectors ? 1 : 0)
    << " -DMRT_SERIAL_SCAN=" << (t.serial_scan ? 1 : 0)
    << " -DMRT_CHT_TILE_X=" << t.cht_tile_x << " -DMRT_CHT_TILE_Y=" << t.cht_tile_y
    << " -DMRT_CHT_LOCAL=" << t.cht_local << " -DMRT_COMPACT_LOCAL=" << t.compact_local;
  return o.str();
}

}  // namespace mrt::cl
