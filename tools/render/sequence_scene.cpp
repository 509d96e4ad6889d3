#include "sequence_scene.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "optics_spec.hpp"
#include "rng.hpp"
#include "scene_truth.hpp"

namespace mrt::render {
namespace {

// Frame seeds as mrt-render spreads them (neighbouring --seed values share none).
uint64_t frame_seed(uint64_t seed, long frame) { return seed * 1000003ull + static_cast<uint64_t>(frame); }

// Headings at the start: across its seam for a robot put on one (the
// direction to the seam's far side, within 0.4 rad), the leader's for a
// convoy's follower, any other way for the rest.
std::vector<double> start_headings(const SceneSpec& scene, const LayoutRoles& roles, uint64_t seed) {
  Rng rng = Rng::stream(seed, 0x5EA45ull);
  const double cx = scene.width / 2.0, cy = scene.height / 2.0;
  const size_t n = scene.robots.size();
  std::vector<double> heading(n);
  for (size_t i = 0; i < n; ++i) {
    const RobotSpec& r = scene.robots[i];
    const double spread = rng.uniform(-0.4, 0.4), any = rng.uniform(-M_PI, M_PI);
    switch (roles.seam[i]) {
      case LayoutRoles::VerticalSeam: heading[i] = (r.x < cx ? 0 : M_PI) + spread; break;
      case LayoutRoles::HorizontalSeam: heading[i] = (r.y < cy ? M_PI / 2 : -M_PI / 2) + spread; break;
      case LayoutRoles::FourCameraCorner:
        heading[i] = std::atan2((r.y < cy ? 1 : -1), (r.x < cx ? 1 : -1)) + spread;
        break;
      default: heading[i] = any;
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (roles.partner[i] >= 0 && static_cast<size_t>(roles.partner[i]) < i) heading[i] = heading[roles.partner[i]];
  return heading;
}

int truth_id(const RobotSpec& r) { return r.color == MRT_COLOR_BLUE ? r.id + 64 : r.id; }

// Every robot of the frame, shown or not, at its rounded pose.
SceneSpec frame_scene_all(const Sequence& seq, long frame) {
  if (frame < 0 || frame >= static_cast<long>(seq.motion.frames.size()))
    throw std::invalid_argument("sequence: frame " + std::to_string(frame) + " is outside 0.." +
                                std::to_string(seq.motion.frames.size() - 1));
  SceneSpec scene = seq.base;
  const double exposure_s = seq.spec.exposure_ms / 1000;
  for (size_t i = 0; i < seq.robots.size(); ++i) {
    const RobotState& st = seq.motion.frames[frame][i];
    RobotSpec r = seq.robots[i];
    r.x = quantise(st.x, 1e4);
    r.y = quantise(st.y, 1e4);
    r.heading = quantise_heading(st.heading);
    r.motion_x = st.vx * exposure_s;
    r.motion_y = st.vy * exposure_s;
    r.printed_id = seq.faults.printed_id[frame][i];
    scene.robots.push_back(r);
  }
  scene.noise_seed = Rng::stream(frame_seed(seq.spec.seed, frame), 0x4015Eull).next() | 1;
  return scene;
}

}  // namespace

Sequence make_sequence(const SequenceSpec& spec, const LayoutSpec& layout, const SceneSpec& imaging,
                       mrt_bayer bayer) {
  validate_sequence(spec);
  auto bad = [](const std::string& why) { throw std::invalid_argument("sequence: " + why); };
  if (std::any_of(std::begin(layout.distortion), std::end(layout.distortion), [](double d) { return d != 0; }))
    bad("lens distortion is not supported: robots cross the seams, where a distorting lens shows them twice");
  if (std::any_of(std::begin(layout.radius_scale), std::end(layout.radius_scale), [](double k) { return k != 1; }))
    bad("radius scales are not supported: touching robots are 2 R apart at one R");
  if (layout.motion_blur_px != 0) bad("layout motion blur is not used: the blur follows the velocity (exposure)");

  Sequence seq;
  seq.spec = spec;
  seq.layout = layout;
  const double r = layout.radius_px;
  seq.arena.width = layout.width;
  seq.arena.height = layout.height;
  seq.arena.contact_distance = 2 * r;
  // The layout's margin, plus half the travel of a blurred marker.
  seq.arena.wall_margin = layout.margin_r * r + 0.5 * spec.max_speed_px_s * spec.exposure_ms / 1000;
  seq.layout.margin_r = seq.arena.wall_margin / r;
  seq.layout.seed = frame_seed(spec.seed, 0);

  LayoutRoles roles;
  SceneSpec start = random_scene(seq.layout, &roles);
  start.bayer = bayer;
  MotionStart ms;
  for (const RobotSpec& rb : start.robots) ms.x.push_back(rb.x), ms.y.push_back(rb.y);
  ms.heading = start_headings(start, roles, spec.seed);
  ms.partner = roles.partner;
  seq.motion = simulate_motion(spec, seq.arena, ms);

  seq.robots = start.robots;
  std::vector<int> ids;
  for (const RobotSpec& rb : seq.robots) ids.push_back(truth_id(rb));
  seq.faults = plan_faults(spec, ids);

  seq.base = start;
  seq.base.robots.clear();
  seq.base.cables.clear();
  seq.base.glints.clear();
  copy_imaging(imaging, seq.base);
  return seq;
}

SceneSpec sequence_frame_scene(const Sequence& seq, long frame) {
  SceneSpec all = frame_scene_all(seq, frame);
  SceneSpec scene = all;
  scene.robots.clear();
  for (size_t i = 0; i < all.robots.size(); ++i)
    if (!seq.faults.hidden[frame][i]) scene.robots.push_back(all.robots[i]);
  // Cables and glints on the frame's own share of the shown markers.
  LayoutSpec per_frame = seq.layout;
  per_frame.seed = frame_seed(seq.spec.seed, frame);
  add_robot_imperfections(per_frame, scene);
  return scene;
}

mrt::tools::Truth sequence_frame_truth(const Sequence& seq, long frame) {
  const SceneSpec all = frame_scene_all(seq, frame);
  mrt::tools::Truth t = truth_from_scene(all);
  t.fps = seq.spec.fps;
  for (size_t i = 0; i < t.robots.size(); ++i) {
    const RobotState& st = seq.motion.frames[frame][i];
    t.robots[i].vx = quantise(st.vx, 1e3);
    t.robots[i].vy = quantise(st.vy, 1e3);
    t.robots[i].visible = !seq.faults.hidden[frame][i];
  }
  return t;
}

}  // namespace mrt::render
