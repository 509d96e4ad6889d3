// What mrt-calibrate's extrinsics are fitted to (issue 12): robots standing
// at known field positions (found in the image by their IDs), or listed
// floor points with their pixels.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace mrt::calibrate {

struct KnownRobot {
  int id = 0;  // 0..63 red, 64..127 blue (MARKER.md)
  double x_mm = 0, y_mm = 0;
};

// A JSON list [{"id": 5, "x": mm, "y": mm}, ...], or an object whose
// "robots" list holds such entries or field truth ({"id", "field": {"x",
// "y"}}, as shared/testdata/rig4/truth). False with `error` naming the file
// and entry ("known.json: robots[3].id: 200 is outside 0..127") for a
// missing file, bad JSON, a missing or non-numeric field, an ID outside
// 0..127 or listed twice.
bool read_known_robots(const std::string& path, std::vector<KnownRobot>& out, std::string& error);

struct FloorPoint {
  cv::Point2d pixel;  // in the camera image (distorted, as seen)
  cv::Point3d field;  // mm; z = 0 (the floor) unless given
};

// A JSON list [{"pixel": [u, v], "field": [x, y]} or "field": [x, y, z]].
bool read_floor_points(const std::string& path, std::vector<FloorPoint>& out, std::string& error);

}  // namespace mrt::calibrate
