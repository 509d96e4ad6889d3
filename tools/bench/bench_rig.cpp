#include "bench_rig.hpp"

#include <cmath>

namespace mrt::bench {

QuadrantRig quadrant_rig(int width, int height, double radius_px) {
  // Any scale does: the cameras see what the frame shows. 1000 px focal
  // length and 3 mm per px put the cameras 3 m above the markers, as a lab's.
  constexpr double kFocalPx = 1000, kMmPerPx = 3, kMarkerHeightMm = 60;
  QuadrantRig q;
  q.tile_width = width / 2;
  q.tile_height = height / 2;
  q.mm_per_px = kMmPerPx;
  const double distance_mm = kFocalPx * kMmPerPx;
  for (int i = 0; i < 4; ++i) {
    mrt_camera_calibration c{};
    c.id = i;
    c.image_width = q.tile_width;
    c.image_height = q.tile_height;
    const double cx = 0.5 * (q.tile_width - 1), cy = 0.5 * (q.tile_height - 1);
    const double k[9] = {kFocalPx, 0, cx, 0, kFocalPx, cy, 0, 0, 1};
    for (int j = 0; j < 9; ++j) c.camera_matrix[j] = k[j];
    c.distortion_count = 5;
    // Field -> camera: a half turn about x (camera z down, image y along
    // field -y): R = diag(1, -1, -1). Camera centre above the quadrant's
    // centre pixel, whose field point is the frame's pixel about the
    // frame's centre, scaled; tvec = -R C.
    c.rvec[0] = M_PI;
    const double u = (i % 2) * q.tile_width + cx, v = (i / 2) * q.tile_height + cy;
    const double centre_x = (u - 0.5 * (width - 1)) * kMmPerPx, centre_y = -(v - 0.5 * (height - 1)) * kMmPerPx;
    const double centre_z = kMarkerHeightMm + distance_mm;
    c.tvec[0] = -centre_x;
    c.tvec[1] = centre_y;
    c.tvec[2] = centre_z;
    q.cameras.push_back(c);
  }
  mrt_rig_calibration_init(&q.rig);
  q.rig.marker_height_mm = kMarkerHeightMm;
  q.rig.marker_radius_mm = radius_px * kMmPerPx;
  q.rig.camera_count = q.cameras.size();
  q.rig.cameras = q.cameras.data();
  return q;
}

}  // namespace mrt::bench
