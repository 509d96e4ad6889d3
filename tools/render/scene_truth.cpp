#include "scene_truth.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "marker_view.hpp"

namespace mrt::render {
namespace {

// Apparent radii differ from the nominal one only through the cameras'
// scales or lenses; then every robot's is written.
bool radii_vary(const SceneSpec& s) {
  return std::any_of(std::begin(s.radius_scale), std::end(s.radius_scale), [](double k) { return k != 1; }) ||
         std::any_of(std::begin(s.distortion), std::end(s.distortion), [](double d) { return d != 0; });
}

}  // namespace

// Truth files hold the ID a tracker reports (MARKER.md: "ID + 64 for blue
// rings"), so that score.py, which compares ids as written, scores blue
// robots right. The scene keeps the 6-bit barcode value and the colour apart.
// Poses are where the frame shows the robots (image_pose); those the optics
// moved are rounded to the files' precision, the others are the scene's own.
mrt::tools::Truth truth_from_scene(const SceneSpec& scene) {
  mrt::tools::Truth t;
  t.width = scene.width;
  t.height = scene.height;
  t.bayer = scene.bayer;
  t.radius_px = scene.radius_px;
  const bool with_radius = radii_vary(scene);
  for (const RobotSpec& r : scene.robots) {
    const ImagePose p = image_pose(scene, r);
    mrt::tools::TruthRobot tr{r.color == MRT_COLOR_BLUE ? r.id + 64 : r.id, p.x, p.y, p.heading, r.color};
    if (p.x != r.x || p.y != r.y || p.heading != r.heading) {
      tr.x = quantise(p.x, 1e4);
      tr.y = quantise(p.y, 1e4);
      tr.heading = quantise_heading(p.heading);
    }
    if (with_radius) tr.radius = quantise(p.radius, 1e4);
    t.robots.push_back(tr);
  }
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
