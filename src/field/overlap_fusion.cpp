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
  // By field x, so a seed looks only at the sightings within reach in x.
  std::vector<size_t> by_x(s.size());
  std::iota(by_x.begin(), by_x.end(), size_t(0));
  std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) { return s[a].x < s[b].x; });
  std::vector<double> xs(s.size());
  for (size_t k = 0; k < by_x.size(); ++k) xs[k] = s[by_x[k]].x;
  const double reach = config.merge_distance_radii * marker_radius_mm;
  std::vector<bool> claimed(s.size(), false);
  std::vector<FusedRobot> robots;
  std::vector<size_t> group;
  constexpr size_t kNone = ~size_t(0);
  size_t nearest[32];
  double nearest_d2[32];
  for (size_t seed : order) {
    if (claimed[seed]) continue;
    claimed[seed] = true;
    const Sighting &a = s[seed];
    // One sighting per other camera: its nearest within reach.
    std::fill(nearest, nearest + 32, kNone);
    const auto from = std::lower_bound(xs.begin(), xs.end(), a.x - reach) - xs.begin();
    for (size_t k = size_t(from); k < xs.size() && xs[k] <= a.x + reach; ++k) {
      const size_t j = by_x[k];
      const int c = s[j].camera_index;
      if (claimed[j] || c == a.camera_index) continue;
      const double d2 = (s[j].x - a.x) * (s[j].x - a.x) + (s[j].y - a.y) * (s[j].y - a.y);
      if (d2 > reach * reach || (nearest[c] != kNone && d2 >= nearest_d2[c])) continue;
      nearest[c] = j;
      nearest_d2[c] = d2;
    }
    group.assign(1, seed);
    uint32_t mask = 1u << a.camera_index;
    for (int c = 0; c < 32; ++c)
      if (nearest[c] != kNone) {
        claimed[nearest[c]] = true;
        mask |= 1u << c;
        group.push_back(nearest[c]);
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
