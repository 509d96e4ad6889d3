// Robots seen by two or more overlapping cameras, reported once: the
// sightings of all cameras on the field are grouped (one per camera, within
// FieldConfig::merge_distance_radii marker radii) and each group's position
// and heading are the weighted means of its sightings, weighted by each
// ring's margin from its image border and its confidence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "field/field_config.hpp"

namespace mrt::field {

struct Sighting {
  int camera_index = 0;  // 0..31 (MRT_MAX_CAMERAS is 16): the camera's bit in FusedRobot::camera_mask
  double x = 0, y = 0;   // field mm
  double heading = 0;    // field rad, NaN if unknown
  int id = -1;           // -1 unknown
  double confidence = 0;
  double weight = 0;     // sighting_weight()
};

struct FusedRobot {
  double x = 0, y = 0, heading = 0;  // heading NaN when no sighting had one
  size_t best = 0;            // the sighting of the largest weight: its camera reports the robot
  size_t id_source = 0;       // the most confident sighting with an ID (best when none has one)
  uint32_t camera_mask = 0;   // bit camera_index of each camera that saw it
  size_t sightings = 0;
};

// The weight of a ring `border_px` from its image's border, radius
// `radius_px`, of decoder confidence `confidence`.
double sighting_weight(double border_px, double radius_px, double confidence, const FieldConfig &config);

// Groups the sightings of every camera of one frame into robots.
std::vector<FusedRobot> fuse_sightings(const std::vector<Sighting> &sightings, double marker_radius_mm,
                                       const FieldConfig &config);

}  // namespace mrt::field
