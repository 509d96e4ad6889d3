// Ground-truth files (NAME.json next to NAME.pgm) in shared/MARKER.md's format.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::tools {

struct TruthRobot {
  int id = 0;  // as a tracker reports it: 0..63 red rings, 64..127 blue rings
  double x = 0, y = 0, heading = 0;
  mrt_color color = MRT_COLOR_RED;
  // "radius" (an extra key, MARKER.md allows them): the ring's apparent
  // radius in px where cameras or lenses make it differ from radius_px;
  // absent = not known.
  std::optional<double> radius = std::nullopt;
  // Sequence truth (shared/testdata/seq16, read by shared/tools/score_tracks.py):
  // the true velocity at the frame's mid-exposure in px/s, and whether the
  // marker shows at all ("visible": false = hidden, as if occluded; the robot
  // is still there). Absent in single-frame truth.
  std::optional<double> vx = std::nullopt, vy = std::nullopt;
  std::optional<bool> visible = std::nullopt;
};

struct Truth {
  int width = 0, height = 0;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  double radius_px = 13.0;
  std::optional<double> fps = std::nullopt;  // frames per second of a sequence
  std::vector<TruthRobot> robots;
};

// Missing "color" reads as red (the single-colour default of MARKER.md).
// Other keys than these are ignored.
bool read_truth(const std::string& path, Truth& out, std::string& error);
bool parse_truth(const std::string& text, Truth& out, std::string& error);

// Writes atomically (temporary file + rename), keys in MARKER.md's order.
bool write_truth(const std::string& path, const Truth& truth, std::string& error);
std::string format_truth(const Truth& truth);

const char* color_name(mrt_color color);

}  // namespace mrt::tools
