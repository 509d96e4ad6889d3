#include "scene_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "distractor_shape.hpp"
#include "marker_view.hpp"
#include "rng.hpp"
#include "scene_truth.hpp"
#include "tile_lens.hpp"

namespace mrt::render {
namespace {

constexpr int kAttempts = 20000;

void bad_layout(const std::string& why) { throw std::invalid_argument("layout: " + why); }

void validate_imperfections(const LayoutSpec& s) {
  if (!(s.motion_blur_px >= 0 && s.motion_blur_px <= 200)) bad_layout("motion blur must be 0..200 px");
  for (double f : {s.motion_fraction, s.cable_fraction, s.glint_fraction})
    if (!(f >= 0 && f <= 1)) bad_layout("motion, cable and glint fractions must be 0..1");
  if (!(s.cable_width_px > 0 && s.cable_width_px <= 100)) bad_layout("cable width must be in (0, 100] px");
}

void validate(const LayoutSpec& s) {
  if (s.width < 8 || s.height < 8 || s.width > 32768 || s.height > 32768)
    bad_layout("width and height must be 8..32768");
  if (!(s.radius_px >= 2.0 && s.radius_px <= 1000.0)) bad_layout("radius must be 2..1000 px");
  if (s.robots < 0 || s.robots > 100000) bad_layout("robot count must be 0..100000");
  if (!(s.touching_fraction >= 0 && s.touching_fraction <= 1)) bad_layout("touching fraction must be 0..1");
  if (!(s.blue_fraction >= 0 && s.blue_fraction <= 1)) bad_layout("blue fraction must be 0..1");
  if (s.distractors < 0 || s.distractors > 10000) bad_layout("distractor count must be 0..10000");
  if (!(s.margin_r >= 1.0)) bad_layout("margin must be at least 1 R (markers must lie inside the frame)");
  if (2 * s.margin_r * s.radius_px >= std::min(s.width, s.height))
    bad_layout("frame too small for one marker with the margin");
  for (int k = 0; k < 4; ++k) {
    if (!(s.distortion[k] >= 0 && s.distortion[k] <= 0.15)) bad_layout("distortion must be 0..0.15");
    if (!(s.radius_scale[k] >= 0.25 && s.radius_scale[k] <= 4)) bad_layout("radius scales must be 0.25..4");
  }
  validate_imperfections(s);
}

bool any_distortion(const LayoutSpec& s) {
  return std::any_of(std::begin(s.distortion), std::end(s.distortion), [](double d) { return d != 0; });
}

// Distance from a point to camera k's tile (0 inside), tile edges half a
// pixel beyond its outer pixel centres.
double distance_to_tile(const CameraTile& t, double x, double y) {
  const double dx = std::max({t.x0 - 0.5 - x, 0.0, x - (t.x1 - 0.5)});
  const double dy = std::max({t.y0 - 0.5 - y, 0.0, y - (t.y1 - 0.5)});
  return std::hypot(dx, dy);
}

struct Placed {
  double x, y, radius;
};

class Placer {
 public:
  Placer(const LayoutSpec& s, Rng& rng)
      : s_(s), rng_(rng), r_(s.radius_px), keep_clear_(any_distortion(s)) {}

  // The radius of a marker centred at (x, y), as its camera draws it.
  double radius_at(double x, double y) const {
    return r_ * s_.radius_scale[camera_at(s_.width, s_.height, x, y)];
  }
  bool fits(double x, double y) const {
    const double r = radius_at(x, y), reach = r + 0.5 * s_.motion_blur_px;
    const double m = s_.margin_r * r + 0.5 * s_.motion_blur_px;
    if (x < m || y < m || x > s_.width - 1 - m || y > s_.height - 1 - m) return false;
    for (const Placed& p : pts_) {
      const double min_dist = p.radius + r;
      if ((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) < min_dist * min_dist) return false;
    }
    return !keep_clear_ || clear_of_other_cameras(x, y, reach, r);
  }
  void add(double x, double y) { pts_.push_back({x, y, radius_at(x, y)}); }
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
      double phi = rng_.uniform(-M_PI, M_PI), d = rng_.uniform(2.0, 2.1) * radius_at(x, y);
      double x2 = quantise(x + d * std::cos(phi), 1e4), y2 = quantise(y + d * std::sin(phi), 1e4);
      add(x, y);
      if (fits(x2, y2)) return add(x2, y2), true;
      pts_.pop_back();
    }
    return false;
  }
  const std::vector<Placed>& points() const { return pts_; }

 private:
  // Every other camera's lens images the centre at least reach + gap
  // outside that camera's tile (the keep-out of scene_layout.hpp).
  bool clear_of_other_cameras(double x, double y, double reach, double gap) const {
    const int own = camera_at(s_.width, s_.height, x, y);
    for (int k = 0; k < 4; ++k) {
      if (k == own) continue;
      const CameraTile tile = camera_tile(s_.width, s_.height, k);
      double xd, yd;
      TileLens(tile, s_.distortion[k]).distort(x, y, xd, yd);
      if (distance_to_tile(tile, xd, yd) < reach + gap) return false;
    }
    return true;
  }

  const LayoutSpec& s_;
  Rng& rng_;
  double r_;
  bool keep_clear_;
  std::vector<Placed> pts_;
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

// Which robots get an imperfection: the first lround(fraction * n) of a
// seed-shuffled order, so a larger share keeps the smaller one's robots.
std::vector<bool> chosen_share(size_t n, double fraction, Rng& rng) {
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  for (size_t i = n; i-- > 1;) std::swap(order[i], order[rng.below(static_cast<int>(i + 1))]);
  std::vector<bool> chosen(n, false);
  const auto take = static_cast<size_t>(std::lround(fraction * static_cast<double>(n)));
  for (size_t i = 0; i < take; ++i) chosen[order[i]] = true;
  return chosen;
}

// A point uniform in the disc of radius r about (x, y).
void point_in_disc(double x, double y, double r, Rng& rng, double& px, double& py) {
  const double rad = r * std::sqrt(rng.uniform()), phi = rng.uniform(-M_PI, M_PI);
  px = x + rad * std::cos(phi);
  py = y + rad * std::sin(phi);
}

// Every robot draws its values whether chosen or not, so the chosen ones
// keep theirs when the share or the length changes.
void add_motion(const LayoutSpec& s, SceneSpec& scene) {
  if (s.motion_blur_px == 0) return;
  Rng rng = Rng::stream(s.seed, 0x307102ull);
  const std::vector<bool> moves = chosen_share(scene.robots.size(), s.motion_fraction, rng);
  for (size_t i = 0; i < scene.robots.size(); ++i) {
    const double length = s.motion_blur_px * rng.uniform(), dir = rng.uniform(-M_PI, M_PI);
    if (!moves[i]) continue;
    scene.robots[i].motion_x = length * std::cos(dir);
    scene.robots[i].motion_y = length * std::sin(dir);
  }
}

void add_cables(const LayoutSpec& s, SceneSpec& scene) {
  if (s.cable_fraction == 0) return;
  Rng rng = Rng::stream(s.seed, 0xCAB1E5ull);
  const std::vector<bool> cabled = chosen_share(scene.robots.size(), s.cable_fraction, rng);
  for (size_t i = 0; i < scene.robots.size(); ++i) {
    const RobotSpec& rb = scene.robots[i];
    const double r = marker_view(scene, rb).radius;
    Cable c;
    point_in_disc(rb.x, rb.y, 0.5 * r, rng, c.x, c.y);
    c.angle = rng.uniform(0, M_PI);
    c.half_length = 3 * r;  // from 0.5R off centre it still crosses the whole marker
    c.width = s.cable_width_px;
    if (cabled[i]) scene.cables.push_back(c);
  }
}

void add_glints(const LayoutSpec& s, SceneSpec& scene) {
  if (s.glint_fraction == 0) return;
  Rng rng = Rng::stream(s.seed, 0x611A75ull);
  const std::vector<bool> glinting = chosen_share(scene.robots.size(), s.glint_fraction, rng);
  for (size_t i = 0; i < scene.robots.size(); ++i) {
    const RobotSpec& rb = scene.robots[i];
    Glint g;
    point_in_disc(rb.x, rb.y, 0.9 * marker_view(scene, rb).radius, rng, g.x, g.y);
    g.sigma = rng.uniform(1, 2);
    g.level = 200;
    if (glinting[i]) scene.glints.push_back(g);
  }
}

}  // namespace

void add_robot_imperfections(const LayoutSpec& s, SceneSpec& scene) {
  validate_imperfections(s);
  add_motion(s, scene);
  add_cables(s, scene);
  add_glints(s, scene);
}

SceneSpec random_scene(const LayoutSpec& s, LayoutRoles* roles) {
  validate(s);
  Rng rng(s.seed);
  const double r = s.radius_px;
  Placer placer(s, rng);

  // Robots on the seams would show in two tiles once the lenses distort.
  int n_seam = s.across_seams && !any_distortion(s) && s.robots > 0 ? std::max(1, s.robots / 8) : 0;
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
  if (roles) {  // the placer's order: seam robots, then pairs, then the rest
    roles->partner.assign(s.robots, -1);
    roles->seam.assign(s.robots, LayoutRoles::NoSeam);
    for (int k = 0; k < n_seam; ++k) roles->seam[k] = k % 3;
    for (int k = 0; k < n_pairs; ++k) {
      roles->partner[n_seam + 2 * k] = n_seam + 2 * k + 1;
      roles->partner[n_seam + 2 * k + 1] = n_seam + 2 * k;
    }
  }

  SceneSpec scene;
  scene.width = s.width;
  scene.height = s.height;
  scene.radius_px = r;
  scene.seed = s.seed;
  std::copy(std::begin(s.distortion), std::end(s.distortion), scene.distortion);
  std::copy(std::begin(s.radius_scale), std::end(s.radius_scale), scene.radius_scale);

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
    rs.x = placer.points()[i].x;
    rs.y = placer.points()[i].y;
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
  add_robot_imperfections(s, scene);
  return scene;
}

}  // namespace mrt::render
