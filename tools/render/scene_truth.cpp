#include "scene_truth.hpp"

namespace mrt::render {

// Truth files hold the ID a tracker reports (MARKER.md: "ID + 64 for blue
// rings"), so that score.py, which compares ids as written, scores blue
// robots right. The scene keeps the 6-bit barcode value and the colour apart.
mrt::tools::Truth truth_from_scene(const SceneSpec& scene) {
  mrt::tools::Truth t;
  t.width = scene.width;
  t.height = scene.height;
  t.bayer = scene.bayer;
  t.radius_px = scene.radius_px;
  for (const RobotSpec& r : scene.robots)
    t.robots.push_back({r.color == MRT_COLOR_BLUE ? r.id + 64 : r.id, r.x, r.y, r.heading, r.color});
  return t;
}

SceneSpec scene_from_truth(const mrt::tools::Truth& truth) {
  SceneSpec s;
  s.width = truth.width;
  s.height = truth.height;
  s.bayer = truth.bayer;
  s.radius_px = truth.radius_px;
  for (const auto& r : truth.robots) s.robots.push_back({r.id & 63, r.x, r.y, r.heading, r.color});
  return s;
}

}  // namespace mrt::render
