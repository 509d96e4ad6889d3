#include "world_frame.hpp"

#include <algorithm>
#include <cmath>

namespace mrt::fuse {
namespace {

constexpr double kDefaultToleranceS = 0.010;  // before any period is measured: half of 50 fps
constexpr size_t kIntervalsKept = 31;
constexpr double kCameraForgetS = 1.0;  // a camera silent this long is no longer expected

}  // namespace

WorldFrameAssembler::WorldFrameAssembler(double fixed_tolerance_s, size_t expected_cameras)
    : fixed_tolerance_s_(fixed_tolerance_s), expected_cameras_(expected_cameras) {}

double WorldFrameAssembler::tolerance_s() const {
  if (fixed_tolerance_s_ > 0) return fixed_tolerance_s_;
  std::vector<double> all;
  for (const auto& [camera, iv] : intervals_) all.insert(all.end(), iv.begin(), iv.end());
  if (all.size() < 3) return kDefaultToleranceS;
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  return 0.5 * all[all.size() / 2];
}

size_t WorldFrameAssembler::expected() const {
  if (expected_cameras_ > 0) return expected_cameras_;
  // The cameras heard from within the last second of the newest frame.
  double newest = -INFINITY;
  for (const auto& [camera, t] : last_t_) newest = std::max(newest, t);
  size_t n = 0;
  for (const auto& [camera, t] : last_t_) n += newest - t <= kCameraForgetS;
  return n;
}

std::optional<WorldFrame> WorldFrameAssembler::close_open() {
  if (!open_) return std::nullopt;
  WorldFrame w = std::move(*open_);
  open_.reset();
  double sum = 0;
  for (const auto& c : w.cameras) sum += c.t_capture;
  w.t_capture = sum / static_cast<double>(w.cameras.size());
  last_closed_t_ = first_t_;
  return w;
}

std::vector<WorldFrame> WorldFrameAssembler::add(CameraFrame frame) {
  std::vector<WorldFrame> out;
  const double tol = tolerance_s();
  if (last_closed_t_ && frame.t_capture < *last_closed_t_ - tol) {
    ++late_;
    return out;
  }
  // The camera's frame period, from its own successive frames.
  if (auto it = last_t_.find(frame.camera_id); it != last_t_.end()) {
    const double dt = frame.t_capture - it->second;
    if (dt > 0 && dt < 1.0) {
      auto& iv = intervals_[frame.camera_id];
      iv.push_back(dt);
      if (iv.size() > kIntervalsKept) iv.pop_front();
    }
  }
  last_t_[frame.camera_id] = frame.t_capture;

  if (open_) {
    const bool same_camera = std::any_of(open_->cameras.begin(), open_->cameras.end(),
                                         [&](const CameraFrame& c) { return c.camera_id == frame.camera_id; });
    if (same_camera || std::fabs(frame.t_capture - first_t_) > tol) {
      if (auto w = close_open()) out.push_back(std::move(*w));
    }
  }
  if (!open_) {
    open_ = WorldFrame{};
    first_t_ = frame.t_capture;
  }
  open_->cameras.push_back(std::move(frame));
  if (open_->cameras.size() >= expected()) {
    if (auto w = close_open()) out.push_back(std::move(*w));
  }
  return out;
}

std::optional<WorldFrame> WorldFrameAssembler::flush() { return close_open(); }

MergedFrame merge_cameras(const WorldFrame& frame, const MergeConfig& config) {
  struct Detection {
    mrt_pose pose;
    uint32_t camera;
  };
  std::vector<Detection> all;
  for (const auto& cam : frame.cameras) {
    for (const auto& p : cam.robots) all.push_back({p, cam.camera_id});
  }
  // Most confident first: they seed the merged robots.
  std::stable_sort(all.begin(), all.end(),
                   [](const Detection& a, const Detection& b) { return a.pose.confidence > b.pose.confidence; });
  struct Group {
    std::vector<const Detection*> members;
  };
  std::vector<Group> groups;
  const double r2 = config.merge_radius_mm * config.merge_radius_mm;
  size_t merged = 0;
  for (const auto& d : all) {
    Group* best = nullptr;
    double best_d2 = r2;
    for (auto& g : groups) {
      const mrt_pose& seed = g.members.front()->pose;
      if (seed.color != d.pose.color) continue;
      if (seed.id != MRT_ID_UNKNOWN && d.pose.id != MRT_ID_UNKNOWN && seed.id != d.pose.id) continue;
      if (std::any_of(g.members.begin(), g.members.end(), [&](const Detection* m) { return m->camera == d.camera; }))
        continue;
      const double dx = seed.x - d.pose.x, dy = seed.y - d.pose.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = &g;
      }
    }
    if (best) {
      best->members.push_back(&d);
      ++merged;
    } else {
      groups.push_back(Group{{&d}});
    }
  }
  MergedFrame out;
  out.merged = merged;
  for (const auto& g : groups) {
    mrt_pose p = g.members.front()->pose;
    double wsum = 0, x = 0, y = 0, hs = 0, hc = 0;
    for (const Detection* m : g.members) {
      // A zero confidence still counts a little: it was seen there.
      const double w = std::max(1e-3, static_cast<double>(m->pose.confidence));
      wsum += w;
      x += w * m->pose.x;
      y += w * m->pose.y;
      if (std::isfinite(m->pose.heading)) {
        hs += w * std::sin(m->pose.heading);
        hc += w * std::cos(m->pose.heading);
      }
      if (p.id == MRT_ID_UNKNOWN) p.id = m->pose.id;
    }
    p.x = static_cast<float>(x / wsum);
    p.y = static_cast<float>(y / wsum);
    p.heading = hs == 0 && hc == 0 ? NAN : static_cast<float>(std::atan2(hs, hc));
    out.robots.push_back(p);
  }
  return out;
}

}  // namespace mrt::fuse
