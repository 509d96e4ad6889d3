#include "scene_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "distractor_shape.hpp"
#include "rng.hpp"

namespace mrt::render {
namespace {

constexpr int kAttempts = 20000;

// Dividing by the integer scale (not multiplying by 1e-4) gives the double
// nearest k / scale, which prints with exactly the intended decimals.
double quantise(double v, double scale) { return std::round(v * scale) / scale; }

void validate(const LayoutSpec& s) {
  auto bad = [](const std::string& why) { throw std::invalid_argument("layout: " + why); };
  if (s.width < 8 || s.height < 8 || s.width > 32768 || s.height > 32768)
    bad("width and height must be 8..32768");
  if (!(s.radius_px >= 2.0 && s.radius_px <= 1000.0)) bad("radius must be 2..1000 px");
  if (s.robots < 0 || s.robots > 100000) bad("robot count must be 0..100000");
  if (!(s.touching_fraction >= 0 && s.touching_fraction <= 1)) bad("touching fraction must be 0..1");
  if (!(s.blue_fraction >= 0 && s.blue_fraction <= 1)) bad("blue fraction must be 0..1");
  if (s.distractors < 0 || s.distractors > 10000) bad("distractor count must be 0..10000");
  if (!(s.margin_r >= 1.0)) bad("margin must be at least 1 R (markers must lie inside the frame)");
  if (2 * s.margin_r * s.radius_px >= std::min(s.width, s.height))
    bad("frame too small for one marker with the margin");
}

class Placer {
 public:
  Placer(const LayoutSpec& s, Rng& rng) : s_(s), rng_(rng), r_(s.radius_px) {}

  bool fits(double x, double y) const {
    const double m = s_.margin_r * r_;
    if (x < m || y < m || x > s_.width - 1 - m || y > s_.height - 1 - m) return false;
    const double min2 = 4.0 * r_ * r_;
    for (const auto& p : pts_)
      if ((p.first - x) * (p.first - x) + (p.second - y) * (p.second - y) < min2) return false;
    return true;
  }
  void add(double x, double y) { pts_.emplace_back(x, y); }
  double rx() { return quantise(rng_.uniform(0, s_.width - 1), 1e4); }
  double ry() { return quantise(rng_.uniform(0, s_.height - 1), 1e4); }

  // Candidate centres are quantised before the check, so the rounded truth
  // positions keep every guarantee.
  bool place_random() {
    for (int a = 0; a < kAttempts; ++a) {
      double x = rx(), y = ry();
      if (fits(x, y)) return add(x, y), true;
    }
    return false;
  }
  bool place_on_seam(int k) {
    const double cx = s_.width / 2.0, cy = s_.height / 2.0;
    for (int a = 0; a < kAttempts; ++a) {
      // Within half a radius of the seam, so the ring straddles it; every
      // third one near the four-camera corner.
      double off1 = rng_.uniform(-0.5, 0.5) * r_, off2 = rng_.uniform(-0.5, 0.5) * r_;
      double x, y;
      if (k % 3 == 0) x = cx + off1, y = ry();
      else if (k % 3 == 1) x = rx(), y = cy + off1;
      else x = cx + off1 + (a > 100 ? rng_.uniform(-6, 6) * r_ : 0), y = cy + off2;
      x = quantise(x, 1e4);
      y = quantise(y, 1e4);
      if (fits(x, y)) return add(x, y), true;
    }
    return false;
  }
  bool place_touching_pair() {
    for (int a = 0; a < kAttempts; ++a) {
      double x = rx(), y = ry();
      if (!fits(x, y)) continue;
      double phi = rng_.uniform(-M_PI, M_PI), d = rng_.uniform(2.0, 2.1) * r_;
      double x2 = quantise(x + d * std::cos(phi), 1e4), y2 = quantise(y + d * std::sin(phi), 1e4);
      add(x, y);
      if (fits(x2, y2)) return add(x2, y2), true;
      pts_.pop_back();
    }
    return false;
  }
  const std::vector<std::pair<double, double>>& points() const { return pts_; }

 private:
  const LayoutSpec& s_;
  Rng& rng_;
  double r_;
  std::vector<std::pair<double, double>> pts_;
};

Distractor random_distractor(int k, double r, const LayoutSpec& s, Rng& rng) {
  Distractor d;
  d.kind = static_cast<Distractor::Kind>(k % 3);
  d.x = rng.uniform(0, s.width - 1);
  d.y = rng.uniform(0, s.height - 1);
  d.angle = rng.uniform(-M_PI, M_PI);
  switch (d.kind) {
    case Distractor::Disc:  // bigger than a marker: a ring detector must not fire on it
      d.a = rng.uniform(1.2, 2.5) * r;
      break;
    case Distractor::Rect:
      d.a = rng.uniform(1.0, 2.5) * r;
      d.b = rng.uniform(0.5, 1.5) * r;
      break;
    case Distractor::Line:
      d.a = rng.uniform(3.0, 6.0) * r;
      d.b = rng.uniform(0.1, 0.25) * r;
      break;
  }
  // Ring-coloured, with some spread; blue only when blue rings exist.
  bool blue = s.blue_fraction > 0 && rng.uniform() < 0.5;
  auto hi = static_cast<uint8_t>(rng.uniform(190, 235));
  auto lo1 = static_cast<uint8_t>(rng.uniform(25, 60)), lo2 = static_cast<uint8_t>(rng.uniform(25, 70));
  if (blue) d.r = lo1, d.g = lo2, d.b_ = hi;
  else d.r = hi, d.g = lo1, d.b_ = lo2;
  return d;
}

}  // namespace

SceneSpec random_scene(const LayoutSpec& s) {
  validate(s);
  Rng rng(s.seed);
  const double r = s.radius_px;
  Placer placer(s, rng);

  int n_seam = s.across_seams && s.robots > 0 ? std::max(1, s.robots / 8) : 0;
  int n_pairs = static_cast<int>(std::floor(s.touching_fraction * s.robots / 2.0));
  n_pairs = std::min(n_pairs, (s.robots - n_seam) / 2);
  auto fail = [&](const char* what) {
    throw std::runtime_error("layout: could not place " + std::string(what) + " after " +
                             std::to_string(kAttempts) + " tries (" + std::to_string(s.robots) +
                             " robots of R=" + std::to_string(r) + " in " + std::to_string(s.width) +
                             "x" + std::to_string(s.height) + "); use fewer robots or a bigger frame");
  };
  for (int k = 0; k < n_seam; ++k)
    if (!placer.place_on_seam(k)) fail("a robot on a camera seam");
  for (int k = 0; k < n_pairs; ++k)
    if (!placer.place_touching_pair()) fail("a touching pair");
  while (static_cast<int>(placer.points().size()) < s.robots)
    if (!placer.place_random()) fail("a robot");

  SceneSpec scene;
  scene.width = s.width;
  scene.height = s.height;
  scene.radius_px = r;
  scene.seed = s.seed;

  // Colours: an exact share, on randomly chosen robots.
  const int n = s.robots;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
  const int n_blue = static_cast<int>(std::lround(s.blue_fraction * n));
  std::vector<mrt_color> colour(n, MRT_COLOR_RED);
  for (int i = 0; i < n_blue; ++i) colour[order[i]] = MRT_COLOR_BLUE;

  // Ids: a shuffled deck of 0..63 per colour, reshuffled only when used up.
  std::vector<int> deck[2];
  auto draw = [&](int c) {
    if (!s.unique_ids) return rng.below(64);
    if (deck[c].empty()) {
      deck[c].resize(64);
      std::iota(deck[c].begin(), deck[c].end(), 0);
      for (int i = 63; i > 0; --i) std::swap(deck[c][i], deck[c][rng.below(i + 1)]);
    }
    int id = deck[c].back();
    deck[c].pop_back();
    return id;
  };
  for (int i = 0; i < n; ++i) {
    RobotSpec rs;
    rs.x = placer.points()[i].first;
    rs.y = placer.points()[i].second;
    // Drawn inside (-pi, pi] with room for the rounding, so it stays on the grid.
    rs.heading = quantise(rng.uniform(-3.141592, 3.141592), 1e6);
    rs.color = colour[i];
    rs.id = draw(colour[i] == MRT_COLOR_BLUE ? 1 : 0);
    scene.robots.push_back(rs);
  }

  for (int k = 0; k < s.distractors; ++k) {
    bool placed = false;
    for (int a = 0; a < kAttempts && !placed; ++a) {
      Distractor d = random_distractor(k, r, s, rng);
      placed = true;
      for (const RobotSpec& rs : scene.robots)
        if (distractor_distance(d, rs.x, rs.y) < 1.3 * r) {
          placed = false;
          break;
        }
      if (placed) scene.distractors.push_back(d);
    }
    if (!placed) fail("a distractor clear of the markers");
  }
  return scene;
}

}  // namespace mrt::render
