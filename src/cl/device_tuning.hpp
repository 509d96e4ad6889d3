// Tuning values of the kernels, chosen per device in this one place and handed
// to the kernels as -D defines (CLBlast's way). Kernels never hard-code them.
#pragma once

#include <CL/cl.h>

#include <string>

namespace mrt::cl {

struct DeviceTuning {
  // 2-D work-group shape of the per-pixel kernels (segment, sobel, csw), in
  // work-items; each item computes pixel_vec consecutive pixels (4, 8 or 16)
  // of pixel_rows consecutive rows, so a group covers
  // pixel_local_x * pixel_vec x pixel_local_y * pixel_rows pixels.
  size_t pixel_local_x = 64;
  size_t pixel_local_y = 4;
  size_t pixel_vec = 8;
  size_t pixel_rows = 2;
  // Whether the device handles unaligned vector loads and stores natively
  // (CPUs): the kernels then use plain vector accesses where vloadN/vstoreN
  // would be split into bytes (MRT_UNALIGNED_VECTORS, kernels/prelude.cl).
  bool unaligned_vectors = false;
  // Whether Sobel and CSW skip empty blocks through the block maps
  // (kernels/prelude.cl). A block is one work-item's pixels: on CPUs 16 x 8,
  // where a map lookup is cheap against the block's work; GPUs' 4 x 1 items
  // would read dozens of map bytes for CSW's reach, so they keep the full
  // pass until measured on one.
  bool block_maps = false;
  // Whether a work-group's list reservation scans its counts with one item
  // (MRT_SERIAL_SCAN, kernels/prelude.cl): on CPUs each barrier costs a loop
  // over the group's items, on GPUs the serial loop would idle the rest.
  bool serial_scan = false;
  // Accumulator tile of one CHT work-group (in detection-grid pixels) and its
  // work-group size.
  size_t cht_tile_x = 64;
  size_t cht_tile_y = 16;
  size_t cht_local = 256;
  // Work-group size of candidate compaction (items scanned per group) and
  // the pixels each of its items scans (in runs of pixel_vec): the host
  // launches compact_groups() groups.
  size_t compact_local = 256;
  size_t compact_item_pixels = 8;
};

// The tuning for a device (by type, vendor and name).
DeviceTuning tuning_for_device(cl_device_id device);

// "-DMRT_PIXEL_LX=64 -DMRT_PIXEL_LY=4 -DMRT_PIXEL_VEC=8 -DMRT_PIXEL_ROWS=2 ..." for clBuildProgram.
std::string tuning_defines(const DeviceTuning &t);

// Work-items along x and y of a per-pixel launch over width x height pixels
// (before rounding up to the work-group shape).
inline size_t pixel_items_x(const DeviceTuning &t, size_t width) {
  return (width + t.pixel_vec - 1) / t.pixel_vec;
}
inline size_t pixel_items_y(const DeviceTuning &t, size_t height) {
  return (height + t.pixel_rows - 1) / t.pixel_rows;
}

// Work-groups of a compaction launch over `pixels` scores (all planes).
inline size_t compact_groups(const DeviceTuning &t, size_t pixels) {
  const size_t per_group = t.compact_local * t.compact_item_pixels;
  return (pixels + per_group - 1) / per_group;
}

}  // namespace mrt::cl
