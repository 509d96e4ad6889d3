// One field scene (robots at field positions, mm) seen through every camera
// of a calibrated rig (issue 12): each camera pixel is traced back through
// the lens (undistort) and its ray met with the marker plane, where the
// marker is sampled (4 x 4 samples per pixel near its edges, as the
// renderer's single frames do), so rings come out as the distorted ellipses
// a real lens shows. The floor (z = 0) is sampled the same way. Truth: the
// field truth (shared/testdata/rig4/truth) and, per camera, the pixel truth
// of the robots wholly in its image (cv::projectPoints of the field truth).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/rig_file.hpp"
#include "common/truth_json.hpp"
#include "pixel_rays.hpp"
#include "scene_spec.hpp"
#include "sensor_mosaic.hpp"

namespace mrt::render {

struct FieldRobot {
  int id = 0;  // 0..63 (the colour is separate, as in the truth files)
  mrt_color color = MRT_COLOR_RED;
  double x_mm = 0, y_mm = 0;  // marker centre on the field (MARKER.md's field frame)
  double heading = 0;         // rad, counter-clockwise from +x
};

struct FieldScene {
  double field_x_mm = 6000, field_y_mm = 6000;
  double marker_radius_mm = 50, marker_height_mm = 100;
  std::vector<FieldRobot> robots;
  double floor_level = 90, floor_texture = 12;
  uint64_t seed = 1;  // the floor's texture
};

// `robots` (up to 128: IDs 0..63 each once, red, then blue) at seeded
// places 1.5 R inside the field, centres at least 2.2 R apart. Throws
// std::invalid_argument when they do not fit.
FieldScene random_field_scene(double field_x_mm, double field_y_mm, double marker_radius_mm,
                              double marker_height_mm, int robots, uint64_t seed);

// The scene's floor texture (grey blotches, floor_texture.hpp) over the field
// and 3 m around it, 5 mm a texel (coarser for fields over 6 m a side:
// 4096 texels at most), sampled bilinearly; made once for all cameras.
class FieldFloor {
 public:
  explicit FieldFloor(const FieldScene& scene);
  float at(double x_mm, double y_mm) const;

 private:
  double x0_, y0_, mm_per_texel_;
  int w_ = 0, h_ = 0;
  std::vector<float> texels_;
};

// The scene through camera `cam` (`rays`: that camera's).
RenderedFrame render_rig_camera(const FieldScene& scene, const FieldFloor& floor,
                                const mrt::tools::CameraCalibration& cam, const PixelRays& rays,
                                const SensorSpec& sensor);

// Pixel truth of one camera: the robots whose whole ring (radius R on the
// marker plane) projects inside the image; x, y the projected centre,
// heading that of the projected forward axis, "radius" the mean projected
// ring radius; radius_px the nominal f R / (camera height over the plane).
mrt::tools::Truth camera_truth(const FieldScene& scene, const mrt::tools::CameraCalibration& cam,
                               mrt_bayer bayer);

// Field truth in rig4's layout (truth/NAME.json): "marker_radius_mm",
// "marker_height_mm", "bayer" and per robot id, color, heading and
// "field": {x, y, heading}.
std::string field_truth_json(const FieldScene& scene, mrt_bayer bayer);

}  // namespace mrt::render
