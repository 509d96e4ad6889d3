#include "api/params.hpp"
#include "api/enum_value.hpp"
#include "api/struct_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mrt {

namespace {
// Largest frame side: candidate coordinates are 16 bit and the buffers of a
// 16k x 16k frame are already 256 MiB each.
constexpr int kMaxSide = 16384;

// One struct size field of mrt_params against its struct.
bool struct_size_ok(const char *field, size_t size, size_t min, size_t own, std::string &m) {
  m = mrt::struct_size_problem(field, size, min, own, "mrt_params_default()");
  return m.empty();
}

bool hsv_ok(const mrt_hsv_range &r) {
  return r.h_low < 180 && r.h_high < 180 && r.s_low <= r.s_high && r.v_low <= r.v_high;
}
}  // namespace

int effective_stride(const mrt_params &p) { return p.stride ? p.stride : p.width; }

int effective_vote_threshold(const mrt_params &p) {
  // 62.5 % of the votes, the reference design's threshold (10 of 16).
  return p.vote_threshold ? p.vote_threshold : (p.votes * 5 + 7) / 8;
}

float effective_radius_min(const mrt_params &p) {
  return p.radius_min_px > 0 ? p.radius_min_px : MRT_RADIUS_RANGE_LOW * p.radius_px;
}

float effective_radius_max(const mrt_params &p) {
  return p.radius_max_px > 0 ? p.radius_max_px : MRT_RADIUS_RANGE_HIGH * p.radius_px;
}

float effective_cluster_distance(const mrt_params &p) {
  return p.cluster_distance > 0 ? p.cluster_distance : 0.8f * p.radius_px;
}

mrt_status read_params(const mrt_params &caller, mrt_params &out, std::string &m) {
  if (!struct_size_ok("struct_size", caller.struct_size, MRT_PARAMS_MIN_SIZE, sizeof(mrt_params), m))
    return MRT_INVALID_PARAMETER;
  mrt_params_default_sized(&out, sizeof(mrt_params));
  // The caller's struct is only struct_size bytes long: nothing past it is read.
  std::memcpy(&out, &caller, caller.struct_size);
  // A caller whose struct ends before a size field is older than the
  // struct that field names: it cannot have grown since, take ours.
  const struct {
    const char *name;
    size_t mrt_params::*field;
    size_t min, own;
  } sizes[] = {{"pose_size", &mrt_params::pose_size, MRT_POSE_MIN_SIZE, sizeof(mrt_pose)},
               {"frame_info_size", &mrt_params::frame_info_size, MRT_FRAME_INFO_MIN_SIZE, sizeof(mrt_frame_info)},
               {"rejection_size", &mrt_params::rejection_size, MRT_REJECTION_MIN_SIZE, sizeof(mrt_rejection)},
               {"timings_size", &mrt_params::timings_size, MRT_TIMINGS_MIN_SIZE, sizeof(mrt_timings)}};
  for (const auto &s : sizes)
    if (!struct_size_ok(s.name, out.*s.field, s.min, s.own, m)) return MRT_INVALID_PARAMETER;
  return MRT_SUCCESS;
}

mrt_status validate_params(const mrt_params &p, std::string &m) {
  if (p.width <= 0 || p.height <= 0 || p.width > kMaxSide || p.height > kMaxSide) {
    m = "width and height must be 1.." + std::to_string(kMaxSide) + " (got " + std::to_string(p.width) + " x " +
        std::to_string(p.height) + ")";
    return MRT_INVALID_DIMENSIONS;
  }
  if (p.width % 2 || p.height % 2) {
    m = "width and height must be even: a Bayer mosaic repeats every 2 pixels (got " + std::to_string(p.width) +
        " x " + std::to_string(p.height) + ")";
    return MRT_INVALID_DIMENSIONS;
  }
  if (p.stride != 0 && p.stride < p.width) {
    m = "stride (" + std::to_string(p.stride) + ") is smaller than width (" + std::to_string(p.width) + ")";
    return MRT_INVALID_DIMENSIONS;
  }
  const int bayer = enum_value(p.bayer);
  if (bayer < MRT_BAYER_GRBG || bayer > MRT_BAYER_GBRG) {
    m = "bayer must be MRT_BAYER_GRBG, RGGB, BGGR or GBRG (got " + std::to_string(bayer) + ")";
    return MRT_INVALID_BAYER_PATTERN;
  }
  auto bad = [&m](const std::string &what) {
    m = what;
    return MRT_INVALID_PARAMETER;
  };
  const std::string radius_range = std::to_string(int(MRT_RADIUS_MIN_PX)) + ".." + std::to_string(int(MRT_RADIUS_MAX_PX));
  if (!std::isfinite(p.radius_px) || (p.radius_px != 0 && (p.radius_px < MRT_RADIUS_MIN_PX || p.radius_px > MRT_RADIUS_MAX_PX)))
    return bad("radius_px must be " + radius_range + " px, or 0 to estimate it (got " + std::to_string(p.radius_px) + ")");
  for (const auto &[name, v] : {std::pair<const char *, float>{"radius_min_px", p.radius_min_px},
                                std::pair<const char *, float>{"radius_max_px", p.radius_max_px}})
    if (!std::isfinite(v) || (v != 0 && (v < MRT_RADIUS_MIN_PX || v > MRT_RADIUS_MAX_PX)))
      return bad(std::string(name) + " must be " + radius_range + " px, or 0 for the default range (got " +
                 std::to_string(v) + ")");
  const float lo = effective_radius_min(p), hi = effective_radius_max(p);
  if (p.radius_min_px != 0 && p.radius_max_px != 0 && lo > hi)
    return bad("radius_min_px (" + std::to_string(lo) + ") is above radius_max_px (" + std::to_string(hi) + ")");
  if (p.radius_px != 0 && (p.radius_px < lo || p.radius_px > hi))
    return bad("radius_px (" + std::to_string(p.radius_px) + ") lies outside radius_min_px..radius_max_px (" +
               std::to_string(lo) + ".." + std::to_string(hi) + ")");
  if (p.downscale != 0 && p.downscale != 1) return bad("downscale must be 0 or 1");
  if (p.downscale && p.radius_px != 0 && p.radius_px < MRT_RADIUS_MIN_DOWNSCALED_PX)
    return bad("radius_px " + std::to_string(p.radius_px) + " is below " +
               std::to_string(int(MRT_RADIUS_MIN_DOWNSCALED_PX)) +
               " px, the least with downscale = 1 (too few pixels after the 2x downscale): set downscale = 0 "
               "for radii from " + std::to_string(int(MRT_RADIUS_MIN_PX)) + " px");
  if (p.num_colors != 1 && p.num_colors != 2) return bad("num_colors must be 1 or 2");
  for (int c = 0; c < p.num_colors; ++c)
    if (!hsv_ok(p.colors[c]))
      return bad("colors[" + std::to_string(c) + "]: hue must be 0..179 and low <= high for S and V");
  if (const int d = enum_value(p.detector); d != MRT_DETECTOR_CSW && d != MRT_DETECTOR_CHT)
    return bad("detector must be MRT_DETECTOR_CSW or MRT_DETECTOR_CHT");
  if (p.votes != 16 && p.votes != 32) return bad("votes must be 16 or 32");
  if (p.vote_threshold < 0 || p.vote_threshold > p.votes)
    return bad("vote_threshold must be 0 (automatic) or 1..votes");
  if (p.sobel_threshold < 1 || p.sobel_threshold > 255) return bad("sobel_threshold must be 1..255");
  if (p.sobel_exact != 0 && p.sobel_exact != 1) return bad("sobel_exact must be 0 or 1");
  if (!std::isfinite(p.cluster_distance) || p.cluster_distance < 0 ||
      p.cluster_distance > 4 * (p.radius_px != 0 ? p.radius_px : MRT_RADIUS_MAX_PX))
    return bad("cluster_distance must be 0 (automatic) or up to 4 R");
  if (p.max_robots < 1 || p.max_robots > 65536) return bad("max_robots must be 1..65536");
  if (p.max_candidates < 1024 || p.max_candidates > (1 << 24)) return bad("max_candidates must be 1024..16777216");
  if (p.decode_threads < 0 || p.decode_threads > 256) return bad("decode_threads must be 0..256");
  if (p.unique_ids != 0 && p.unique_ids != 1) return bad("unique_ids must be 0 or 1");
  if (p.white_balance != 0 && p.white_balance != 1)
    return bad("white_balance must be 0 or 1 (got " + std::to_string(p.white_balance) + ")");
  for (const auto &[name, n] : {std::pair<const char *, int>{"white_balance_cols", p.white_balance_cols},
                                std::pair<const char *, int>{"white_balance_rows", p.white_balance_rows}})
    if (n < 1 || n > MRT_WHITE_BALANCE_MAX_REGIONS)
      return bad(std::string(name) + " must be 1.." + std::to_string(MRT_WHITE_BALANCE_MAX_REGIONS) + " (got " +
                 std::to_string(n) + ")");
  return MRT_SUCCESS;
}

detect::DetectionConfig detection_config(const mrt_params &p) {
  detect::DetectionConfig c;
  c.width = p.width;
  c.height = p.height;
  c.bayer = p.bayer;
  c.step = p.downscale ? 2 : 1;
  c.num_colors = p.num_colors;
  c.colors[0] = p.colors[0];
  c.colors[1] = p.colors[1];
  c.detector = p.detector;
  c.votes = p.votes;
  c.vote_threshold = effective_vote_threshold(p);
  c.sobel_threshold = p.sobel_threshold;
  c.sobel_exact = p.sobel_exact != 0;
  c.radius_px = p.radius_px;
  // The Sobel band of the thin ring is centred near its mid-line, 0.92 R.
  c.circle_radius = 0.92f * p.radius_px / c.step;
  c.max_candidates = uint32_t(p.max_candidates);
  return c;
}

decode::DecoderConfig decoder_config(const mrt_params &p) {
  decode::DecoderConfig c;
  c.radius_px = p.radius_px;
  c.radius_min_px = effective_radius_min(p);
  c.radius_max_px = effective_radius_max(p);
  c.bayer = p.bayer;
  c.num_colors = p.num_colors;
  c.unique_ids = p.unique_ids != 0;
  return c;
}

std::vector<float> radius_search_steps(const mrt_params &p) {
  // Each step's default range, 0.8 .. 1.2 of it, meets the next's: a ratio
  // of 1.4 leaves them overlapping by a few per cent either side.
  constexpr float kRatio = 1.4f;
  const float lo = std::max(p.radius_min_px > 0 ? p.radius_min_px : MRT_RADIUS_MIN_PX,
                            p.downscale ? MRT_RADIUS_MIN_DOWNSCALED_PX : 0.0f);
  const float hi = p.radius_max_px > 0 ? p.radius_max_px : MRT_RADIUS_MAX_PX;
  std::vector<float> steps;
  for (float r = lo / MRT_RADIUS_RANGE_LOW; r * MRT_RADIUS_RANGE_LOW <= hi; r *= kRatio)
    steps.push_back(std::min(r, hi));
  if (steps.empty()) steps.push_back(hi);
  return steps;
}

}  // namespace mrt

extern "C" void mrt_params_default_sized(mrt_params *caller, size_t struct_size) {
  if (!caller || struct_size < MRT_PARAMS_MIN_SIZE) return;
  mrt_params d{};
  mrt_params *p = &d;
  p->struct_size = struct_size;
  p->pose_size = sizeof(mrt_pose);
  p->frame_info_size = sizeof(mrt_frame_info);
  p->rejection_size = sizeof(mrt_rejection);
  p->timings_size = sizeof(mrt_timings);
  p->bayer = MRT_BAYER_GRBG;
  p->radius_px = 13.0f;
  p->num_colors = 1;
  p->colors[0] = mrt_hsv_range{160, 20, 70, 255, 40, 255};
  p->colors[1] = mrt_hsv_range{95, 135, 70, 255, 40, 255};
  p->downscale = 1;
  p->detector = MRT_DETECTOR_CSW;
  p->votes = 16;
  p->sobel_threshold = 32;
  p->max_robots = 1024;
  p->max_candidates = 262144;
  p->unique_ids = 1;
  p->white_balance = 1;
  p->white_balance_cols = 2;
  p->white_balance_rows = 2;
  // A caller's struct from a newer header is longer than ours: its fields
  // past ours are zeroed (and mrt_tracker_create refuses that size, naming
  // struct_size); an older header's struct gets the fields it has.
  if (struct_size > sizeof d) std::memset(reinterpret_cast<char *>(caller) + sizeof d, 0, struct_size - sizeof d);
  std::memcpy(caller, &d, std::min(struct_size, sizeof d));
}
