// mrt_filter_*: the C boundary of the multi-robot filter (src/track/).
// Everything the caller gives is checked here, before the filter changes,
// so a bad call leaves the tracks as they were.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "api/enum_value.hpp"
#include "api/guard.hpp"
#include "api/struct_size.hpp"
#include "track/track_table.hpp"

struct mrt_filter {
  explicit mrt_filter(const mrt::track::FilterConfig &config) : table(config) {}
  mrt::track::TrackTable table;
  std::vector<mrt::track::Measurement> frame;  // reused from call to call
  size_t pose_size = sizeof(mrt_pose), track_size = sizeof(mrt_track);  // the caller's strides
  bool has_update = false;
};

namespace {

using mrt::enum_value;
using mrt::track::FilterConfig;

// The longest time parameter (s), and the largest |x|, |y| of a pose: far
// past any arena in px or mm, and small enough that a track's state stays
// finite.
constexpr double kMaxTimeS = 3600;
constexpr float kMaxCoordinate = 1e7f;

// The tunable fields, one list for both directions: mrt_filter_params and
// FilterConfig name them alike.
template <typename From, typename To>
void copy_tunables(const From &f, To &t) {
  t.max_speed = f.max_speed;
  t.max_acceleration = f.max_acceleration;
  t.gate_sigmas = f.gate_sigmas;
  t.position_noise = f.position_noise;
  t.heading_noise = f.heading_noise;
  t.acceleration_noise = f.acceleration_noise;
  t.angular_acceleration_noise = f.angular_acceleration_noise;
  t.coast_s = f.coast_s;
  t.tentative_coast_s = f.tentative_coast_s;
  t.confirm_hits = f.confirm_hits;
  t.max_tracks = f.max_tracks;
  t.id_memory_s = f.id_memory_s;
  t.id_min_support = f.id_min_support;
  t.id_switch_ratio = f.id_switch_ratio;
  t.id_mismatch_cost = f.id_mismatch_cost;
}

mrt_filter_params params_from(const FilterConfig &c) {
  mrt_filter_params p{};
  copy_tunables(c, p);
  return p;
}

FilterConfig config_from(const mrt_filter_params &p) {
  FilterConfig c;
  copy_tunables(p, c);
  return c;
}

std::string size_problem(const char *field, size_t size, size_t min, size_t own) {
  return mrt::struct_size_problem(field, size, min, own, "mrt_filter_params_default()");
}

std::string sizes_problem(const mrt_filter_params &p) {
  std::string m = size_problem("struct_size", p.struct_size, MRT_FILTER_PARAMS_MIN_SIZE, sizeof(mrt_filter_params));
  if (m.empty()) m = size_problem("pose_size", p.pose_size, MRT_FILTER_POSE_MIN_SIZE, sizeof(mrt_pose));
  if (m.empty()) m = size_problem("track_size", p.track_size, MRT_FILTER_TRACK_MIN_SIZE, sizeof(mrt_track));
  return m;
}

// An empty string, or what is wrong with the first bad field.
std::string params_problem(const mrt_filter_params &p) {
  // Upper bounds far past any robot's (in px or mm), low enough that the
  // filter's squares and fourth powers of them stay finite in double.
  struct Positive {
    const char *name;
    double value, most;
  };
  const Positive positive[] = {
      {"max_speed", p.max_speed, 1e7},
      {"max_acceleration", p.max_acceleration, 1e9},
      {"gate_sigmas", p.gate_sigmas, 100},
      {"position_noise", p.position_noise, 1e6},
      {"heading_noise", p.heading_noise, 10},
      {"acceleration_noise", p.acceleration_noise, 1e9},
      {"angular_acceleration_noise", p.angular_acceleration_noise, 1e6},
      {"coast_s", p.coast_s, kMaxTimeS},
      {"tentative_coast_s", p.tentative_coast_s, kMaxTimeS},
      {"id_memory_s", p.id_memory_s, kMaxTimeS},
      {"id_min_support", p.id_min_support, 1e6},
  };
  for (const Positive &f : positive)
    if (!(std::isfinite(f.value) && f.value > 0 && f.value <= f.most))
      return std::string(f.name) + " is " + std::to_string(f.value) + ", must be > 0 and <= " +
             std::to_string(f.most);
  if (!(std::isfinite(p.id_switch_ratio) && p.id_switch_ratio >= 1))
    return "id_switch_ratio is " + std::to_string(p.id_switch_ratio) + ", must be finite and >= 1";
  if (!(std::isfinite(p.id_mismatch_cost) && p.id_mismatch_cost >= 0 &&
        p.id_mismatch_cost < FilterConfig::kMissCost / 4))
    return "id_mismatch_cost is " + std::to_string(p.id_mismatch_cost) + ", must be in 0 .. " +
           std::to_string(FilterConfig::kMissCost / 4);
  if (p.confirm_hits < 1) return "confirm_hits is " + std::to_string(p.confirm_hits) + ", must be >= 1";
  if (p.max_tracks < 1) return "max_tracks is 0, must be >= 1";
  return {};
}

// Whether a pose is one the filter takes (pose_problem says why not).
bool pose_good(const mrt_pose &pose) {
  return std::abs(pose.x) <= kMaxCoordinate && std::abs(pose.y) <= kMaxCoordinate && !std::isinf(pose.heading) &&
         pose.id >= MRT_ID_UNKNOWN && pose.id <= 127 && pose.confidence >= 0 && pose.confidence <= 1 &&
         (enum_value(pose.color) == MRT_COLOR_RED || enum_value(pose.color) == MRT_COLOR_BLUE);
}

// What is wrong with poses[i], a pose that is not pose_good.
std::string pose_problem(const mrt_pose &pose, size_t i) {
  const std::string at = "poses[" + std::to_string(i) + "].";
  if (!(std::abs(pose.x) <= kMaxCoordinate)) return at + "x is " + std::to_string(pose.x) + ", must be finite, |x| <= 1e7";
  if (!(std::abs(pose.y) <= kMaxCoordinate)) return at + "y is " + std::to_string(pose.y) + ", must be finite, |y| <= 1e7";
  if (std::isinf(pose.heading)) return at + "heading is infinite (NaN means none)";
  if (pose.id < MRT_ID_UNKNOWN || pose.id > 127)
    return at + "id is " + std::to_string(pose.id) + ", must be -1 (unknown) .. 127";
  if (!(pose.confidence >= 0 && pose.confidence <= 1))
    return at + "confidence is " + std::to_string(pose.confidence) + ", must be in 0 .. 1";
  const int color = enum_value(pose.color);
  return at + "color is " + std::to_string(color) + ", not an mrt_color";
}

mrt_track track_out(const mrt::track::TrackTable &table, const mrt::track::Track &t) {
  mrt_track o{};
  o.track = t.number;
  o.id = t.reported_id;
  o.color = t.color == 1 ? MRT_COLOR_BLUE : MRT_COLOR_RED;
  o.x = float(t.x.value);
  o.y = float(t.y.value);
  o.heading = t.has_heading ? float(mrt::track::wrap_angle(t.heading.value)) : NAN;
  o.vx = float(t.x.rate);
  o.vy = float(t.y.rate);
  o.omega = t.has_heading ? float(t.heading.rate) : 0.0f;
  o.visibility = float(table.visibility(t));
  o.age_s = float(table.time_s() - t.first_s);
  o.since_seen_s = float(table.time_s() - t.last_seen_s);
  o.hits = t.hits;
  o.confirmed = table.confirmed(t) ? 1 : 0;
  o.id_support = float(t.reported_support);
  return o;
}

}  // namespace

extern "C" {

void mrt_filter_params_default_sized(mrt_filter_params *params, size_t struct_size) {
  if (!params || struct_size < MRT_FILTER_PARAMS_MIN_SIZE) return;
  mrt_filter_params d = params_from(FilterConfig{});
  d.struct_size = std::min(struct_size, sizeof d);
  d.pose_size = sizeof(mrt_pose);
  d.track_size = sizeof(mrt_track);
  std::memcpy(params, &d, d.struct_size);
  if (struct_size > sizeof d)
    std::memset(reinterpret_cast<unsigned char *>(params) + sizeof d, 0, struct_size - sizeof d);
  params->struct_size = struct_size;
}

mrt_status mrt_filter_create(const mrt_filter_params *params, mrt_filter **out) {
  return mrt::guard("mrt_filter_create", [&] {
    if (!out) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_create: out is NULL");
    *out = nullptr;
    if (!params) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_create: params is NULL");
    std::string problem = sizes_problem(*params);
    if (!problem.empty()) return mrt::fail(MRT_INVALID_PARAMETER, "mrt_filter_create: " + problem);
    // The caller's fields, the defaults past its struct_size.
    mrt_filter_params own = params_from(FilterConfig{});
    std::memcpy(&own, params, params->struct_size);
    problem = params_problem(own);
    if (!problem.empty()) return mrt::fail(MRT_INVALID_PARAMETER, "mrt_filter_create: " + problem);
    *out = new mrt_filter(config_from(own));
    (*out)->pose_size = params->pose_size;
    (*out)->track_size = params->track_size;
    return MRT_SUCCESS;
  });
}

void mrt_filter_destroy(mrt_filter *filter) { delete filter; }

mrt_status mrt_filter_update(mrt_filter *filter, const mrt_pose *poses, size_t count, double timestamp_s) {
  return mrt::guard("mrt_filter_update", [&] {
    if (!filter) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_update: filter is NULL");
    if (!poses && count > 0) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_update: poses is NULL but count > 0");
    if (!std::isfinite(timestamp_s))
      return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_update: timestamp_s is " + std::to_string(timestamp_s) +
                                              ", must be finite");
    if (filter->has_update && !(timestamp_s > filter->table.time_s()))
      return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_update: timestamp_s " + std::to_string(timestamp_s) +
                                              " is not after the last update's " +
                                              std::to_string(filter->table.time_s()));
    // The caller's poses, pose_size bytes apart (its header's mrt_pose), each
    // checked and converted in one pass; the table changes only after all
    // of them passed.
    const size_t stride = filter->pose_size, taken = std::min(stride, sizeof(mrt_pose));
    const auto *bytes = reinterpret_cast<const unsigned char *>(poses);
    filter->frame.resize(count);
    for (size_t i = 0; i < count; ++i) {
      mrt_pose p{};
      if (taken == sizeof p)
        std::memcpy(&p, bytes + i * stride, sizeof p);  // a constant size: no library call
      else
        std::memcpy(&p, bytes + i * stride, taken);  // an older header's shorter struct
      if (!pose_good(p)) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_update: " + pose_problem(p, i));
      filter->frame[i] = mrt::track::Measurement{p.x, p.y, p.heading, p.id, enum_value(p.color) == MRT_COLOR_BLUE ? 1 : 0,
                                                  p.confidence};
    }
    filter->table.update(filter->frame, timestamp_s);
    filter->has_update = true;
    return MRT_SUCCESS;
  });
}

mrt_status mrt_filter_tracks(const mrt_filter *filter, mrt_track *out, size_t capacity, size_t *count) {
  return mrt::guard("mrt_filter_tracks", [&] {
    if (!filter) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_tracks: filter is NULL");
    if (!count) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_tracks: count is NULL");
    *count = 0;
    if (!out && capacity > 0) return mrt::fail(MRT_INVALID_VALUE, "mrt_filter_tracks: out is NULL but capacity > 0");
    const auto &tracks = filter->table.tracks();
    const size_t n = tracks.size();
    *count = n;
    const size_t stride = filter->track_size, written = std::min(stride, sizeof(mrt_track));
    for (size_t i = 0; i < n && i < capacity; ++i) {
      const mrt_track t = track_out(filter->table, tracks[i]);
      unsigned char *to = reinterpret_cast<unsigned char *>(out) + i * stride;
      if (written == sizeof t)
        std::memcpy(to, &t, sizeof t);  // a constant size: no library call
      else
        std::memcpy(to, &t, written);  // an older header's shorter struct
    }
    if (capacity < n)
      return mrt::fail(MRT_CAPACITY_TOO_SMALL, "mrt_filter_tracks: the array holds " + std::to_string(capacity) +
                                                   " but there are " + std::to_string(n) + " tracks");
    return MRT_SUCCESS;
  });
}

}  // extern "C"
