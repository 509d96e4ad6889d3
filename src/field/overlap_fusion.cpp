#include "field/overlap_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrt::field {

double sighting_weight(double border_px, double radius_px, double confidence, const FieldConfig &config) {
  const double margin = radius_px > 0 ? (border_px - radius_px) / (config.full_weight_margin_radii * radius_px) : 0;
  return std::max(std::clamp(margin, 0.0, 1.0) * std::clamp(confidence, 0.0, 1.0), config.min_weight);
}

std::vector<FusedRobot> fuse_sightings(const std::vector<Sighting> &s, double marker_radius_mm,
                                       const FieldConfig &config) {
  // Heaviest first: each group is seeded by its best sighting, which takes
  // the nearest unclaimed sighting of every other camera within reach.
  std::vector<size_t> order(s.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s[a].weight > s[b].weight; });
  const double reach = config.merge_distance_radii * marker_radius_mm;
  std::vector<bool> claimed(s.size(), false);
  std::vector<FusedRobot> robots;
  std::vector<size_t> group;
  for (size_t seed : order) {
    if (claimed[seed]) continue;
    claimed[seed] = true;
    group.assign(1, seed);
    uint32_t mask = 1u << s[seed].camera_index;
    // One sighting per other camera: its nearest within reach.
    for (;;) {
      size_t nearest = s.size();
      double nearest_d = reach;
      for (size_t j = 0; j < s.size(); ++j) {
        if (claimed[j] || (mask >> s[j].camera_index) & 1u) continue;
        const double d = std::hypot(s[j].x - s[seed].x, s[j].y - s[seed].y);
        if (d <= nearest_d) {
          nearest_d = d;
          nearest = j;
        }
      }
      if (nearest == s.size()) break;
      claimed[nearest] = true;
      mask |= 1u << s[nearest].camera_index;
      group.push_back(nearest);
    }
    FusedRobot r;
    r.best = seed;
    r.id_source = seed;
    r.camera_mask = mask;
    r.sightings = group.size();
    double w_sum = 0, hx = 0, hy = 0, id_conf = -1;
    for (size_t g : group) {
      r.x += s[g].weight * s[g].x;
      r.y += s[g].weight * s[g].y;
      w_sum += s[g].weight;
      if (!std::isnan(s[g].heading)) {
        hx += s[g].weight * std::cos(s[g].heading);
        hy += s[g].weight * std::sin(s[g].heading);
      }
      if (s[g].id >= 0 && s[g].confidence > id_conf) {
        id_conf = s[g].confidence;
        r.id_source = g;
      }
    }
    r.x /= w_sum;
    r.y /= w_sum;
    r.heading = (hx == 0 && hy == 0) ? std::nan("") : std::atan2(hy, hx);
    if (r.heading <= -M_PI) r.heading += 2 * M_PI;  // (-pi, pi], as MARKER.md's headings
    robots.push_back(r);
  }
  return robots;
}

}  // namespace mrt::field
