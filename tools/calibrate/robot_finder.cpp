#include "robot_finder.hpp"

#include <cmath>

namespace mrt::calibrate {
namespace {

// The library's handles, released however the search ends.
struct Handles {
  mrt_context* context = nullptr;
  mrt_tracker* tracker = nullptr;
  ~Handles() {
    if (tracker) mrt_tracker_destroy(tracker);
    if (context) mrt_context_destroy(context);
  }
};

bool failed(mrt_status s, const char* what, std::string& error) {
  if (s == MRT_SUCCESS) return false;
  error = std::string(what) + ": " + mrt_status_string(s) + ": " + mrt_last_error();
  return true;
}

}  // namespace

bool find_robots(const mrt::tools::GrayImage& frame, const FinderSpec& spec, std::vector<FoundRobot>& out,
                 std::string& error) {
  out.clear();
  Handles h;
  if (failed(mrt_context_create(spec.device.c_str(), &h.context), "mrt_context_create", error)) return false;
  mrt_params p;
  mrt_params_default(&p);
  p.width = frame.width;
  p.height = frame.height;
  p.bayer = spec.bayer;
  p.radius_px = spec.radius_px;
  p.radius_min_px = spec.radius_low * spec.radius_px;
  p.radius_max_px = spec.radius_high * spec.radius_px;
  p.num_colors = spec.blue_rings ? 2 : 1;
  if (failed(mrt_tracker_create(h.context, &p, &h.tracker), "mrt_tracker_create", error)) return false;
  std::vector<mrt_pose> poses(static_cast<size_t>(p.max_robots));
  size_t n = 0;
  if (failed(mrt_track_frame(h.tracker, frame.pixels.data(), frame.pixels.size(), poses.data(), poses.size(), &n,
                             nullptr),
             "mrt_track_frame", error))
    return false;
  for (size_t i = 0; i < n; ++i) out.push_back({poses[i].id, {poses[i].x, poses[i].y}, poses[i].radius});
  return true;
}

}  // namespace mrt::calibrate
