#include "marker_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "distractor_shape.hpp"
#include "floor_texture.hpp"
#include "marker_view.hpp"
#include "rng.hpp"
#include "supersampling.hpp"
#include "tile_lens.hpp"

namespace mrt::render {
namespace {

void validate(const SceneSpec& s) {
  auto bad = [](const std::string& why) { throw std::invalid_argument("render: " + why); };
  if (s.width < 1 || s.height < 1 || s.width > 32768 || s.height > 32768)
    bad("width and height must be 1..32768");
  // Read as the int it is: any int may have been stored there (a C caller,
  // a table of bad specs), and loading an out-of-range value as the enum is
  // undefined.
  int bayer = 0;
  static_assert(sizeof bayer == sizeof s.bayer, "mrt_bayer is int-sized");
  std::memcpy(&bayer, &s.bayer, sizeof bayer);
  if (bayer < MRT_BAYER_GRBG || bayer > MRT_BAYER_GBRG) bad("invalid Bayer pattern");
  if (!(s.radius_px > 0 && s.radius_px <= 10000)) bad("radius must be positive");
  if (!(s.noise_sigma >= 0 && s.noise_sigma <= 255)) bad("noise sigma must be 0..255");
  if (!(s.blur_sigma >= 0 && s.blur_sigma <= 50)) bad("blur sigma must be 0..50");
  if (!(s.light_gradient >= 0 && s.light_gradient < 1)) bad("light gradient must be in [0, 1)");
  if (!std::isfinite(s.floor_level) || !std::isfinite(s.floor_texture)) bad("floor must be finite");
  for (double g : s.camera_gain)
    if (!(g >= 0 && g <= 16)) bad("camera gains must be 0..16");
  for (int k = 0; k < 4; ++k) {
    if (!(s.distortion[k] >= 0 && s.distortion[k] <= 0.15)) bad("distortion must be 0..0.15");
    if (!(s.radius_scale[k] >= 0.25 && s.radius_scale[k] <= 4)) bad("radius scales must be 0.25..4");
    if (!std::isfinite(s.tilt_direction[k])) bad("tilt directions must be finite");
    if (!(s.exposure[k] >= 0 && s.exposure[k] <= 16)) bad("exposures must be 0..16");
    for (double g : s.white_balance[k])
      if (!(g >= 0 && g <= 4)) bad("white balance gains must be 0..4");
  }
  if (!(s.tilt_deg >= 0 && s.tilt_deg <= 60)) bad("tilt must be 0..60 degrees");
  for (const RobotSpec& r : s.robots) {
    if (r.id < 0 || r.id > 63 || r.printed_id < -1 || r.printed_id > 63 || !std::isfinite(r.x) ||
        !std::isfinite(r.y) || !std::isfinite(r.heading))
      bad("robot with id outside 0..63, printed id outside -1..63 or a non-finite pose");
    // The cost grows with the length: one marker position per px of travel.
    if (!(std::hypot(r.motion_x, r.motion_y) <= 200)) bad("robot motion must be at most 200 px");
  }
  for (const Cable& c : s.cables)
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.angle) ||
        !(c.half_length >= 0 && c.half_length <= 1e5) || !(c.width > 0 && c.width <= 100))
      bad("cable with a non-finite place or a length or width out of range");
  for (const Glint& g : s.glints)
    if (!std::isfinite(g.x) || !std::isfinite(g.y) || !(g.sigma > 0 && g.sigma <= 50) ||
        !(g.level >= 0 && g.level <= 1000))
      bad("glint with a non-finite place, sigma outside (0, 50] or level outside 0..1000");
}

using Image = cv::Mat_<cv::Vec3f>;  // R, G, B in sRGB levels 0..255
using Lenses = std::array<TileLens, 4>;

constexpr Rgb kCable{30, 30, 32};

Lenses lenses_of(const SceneSpec& s) {
  return {camera_lens(s, 0), camera_lens(s, 1), camera_lens(s, 2), camera_lens(s, 3)};
}

// Blends `sample(x, y, under)`, the scene's colour at undistorted point
// (x, y) over the colour `under`, into the pixels of camera `tile` that show
// an object lying within `half` px of undistorted point (cx, cy), averaging
// kSamplesPerPixelSide^2 samples per pixel, each taken through the tile's lens.
// `sure(x, y, margin)` says whether everything within `margin` scene px of a
// pixel centre's pre-image is certainly inside (+1: one sample at the
// centre), all outside (-1) or unsure (0), which keeps supersampling to the
// edges; margin covers the pixel's footprint, which the lens enlarges.
template <class Sure, class Sample>
void paint_box(Image& img, const CameraTile& tile, const TileLens& lens, double cx, double cy,
               double half, Sure sure, Sample sample) {
  double xd, yd;
  lens.distort(cx, cy, xd, yd);  // the lens shrinks distances: the image stays within half of it
  const int x0 = std::max(tile.x0, static_cast<int>(std::floor(xd - half - 1)));
  const int x1 = std::min(tile.x1 - 1, static_cast<int>(std::ceil(xd + half + 1)));
  const int y0 = std::max(tile.y0, static_cast<int>(std::floor(yd - half - 1)));
  const int y1 = std::min(tile.y1 - 1, static_cast<int>(std::ceil(yd + half + 1)));
  // Half a pixel diagonal, as far as it can reach in the scene.
  const double margin = 0.75 / lens.min_scale(cx, cy, half);
  double ux, uy;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      lens.undistort(x, y, ux, uy);
      int s = sure(ux, uy, margin);
      if (s < 0) continue;
      cv::Vec3f& px = img(y, x);
      if (s > 0) {
        px = sample(ux, uy, px);
        continue;
      }
      cv::Vec3f acc(0, 0, 0);
      for (int j = 0; j < kSamplesPerPixelSide; ++j)
        for (int i = 0; i < kSamplesPerPixelSide; ++i) {
          lens.undistort(x + sample_offset(i), y + sample_offset(j), ux, uy);
          acc += sample(ux, uy, px);
        }
      px = acc * kSampleWeight;
    }
}

// paint_box in every camera tile: near a seam an object can show in two
// (the layout keeps markers clear of that when lenses distort).
template <class Sure, class Sample>
void paint_object(Image& img, const Lenses& lenses, double cx, double cy, double half, Sure sure,
                  Sample sample) {
  for (int k = 0; k < 4; ++k)
    paint_box(img, camera_tile(img.cols, img.rows, k), lenses[k], cx, cy, half, sure, sample);
}

void paint_distractor(Image& img, const Lenses& lenses, const Distractor& d) {
  const cv::Vec3f colour(d.r, d.g, d.b_);
  auto sure = [&](double x, double y, double margin) {
    double dist = distractor_distance(d, x, y);
    return dist < -margin ? 1 : dist > margin ? -1 : 0;
  };
  auto sample = [&](double x, double y, const cv::Vec3f& under) {
    return distractor_distance(d, x, y) > 0 ? under : colour;
  };
  paint_object(img, lenses, d.x, d.y, distractor_extent(d), sure, sample);
}

// The marker at its camera's scale and tilt, averaged over the exposure: at
// each of `instants` evenly spaced positions along its motion it covers
// what lies under it (the floor stays put).
void paint_marker(Image& img, const SceneSpec& s, const Lenses& lenses, const RobotSpec& r) {
  const MarkerView view = marker_view(s, r);
  const MarkerMapping mapping(view, r.heading);
  const double inv = 1.0 / view.radius, travel = std::hypot(r.motion_x, r.motion_y);
  const int printed = r.printed_id >= 0 ? r.printed_id : r.id;
  // At most 1 px between positions.
  const int instants = travel > 0 ? static_cast<int>(std::ceil(travel)) + 1 : 1;
  // Only "outside" can be decided from the centre: inner parts are too thin
  // to skip supersampling safely. A margin in px reaches 1 / squash times
  // as far in marker units along the tilt.
  auto sure = [&](double x, double y, double margin) {
    double dx = x - r.x, dy = y - r.y;
    if (travel > 0) {  // from the nearest point of the path
      double t = std::clamp((dx * r.motion_x + dy * r.motion_y) / (travel * travel), -0.5, 0.5);
      dx -= t * r.motion_x;
      dy -= t * r.motion_y;
    }
    const double reach = 1.0 + margin * inv / view.squash;
    double u, v;
    mapping.to_marker(dx, dy, u, v);
    return u * u + v * v > reach * reach ? -1 : 0;
  };
  auto sample = [&](double x, double y, const cv::Vec3f& under) {
    cv::Vec3f acc(0, 0, 0);
    Rgb c{};
    for (int i = 0; i < instants; ++i) {
      const double t = instants > 1 ? i / (instants - 1.0) - 0.5 : 0.0;
      double u, v;
      mapping.to_marker(x - (r.x + t * r.motion_x), y - (r.y + t * r.motion_y), u, v);
      acc += marker_part_colour(marker_part_at(u, v, printed), r.color, c) ? cv::Vec3f(c.r, c.g, c.b)
                                                                        : under;
    }
    return instants > 1 ? acc * (1.0f / instants) : acc;
  };
  paint_object(img, lenses, r.x, r.y, view.radius + 0.5 * travel, sure, sample);
}

// Opacity falls from 1 to 0 over 2 px centred on the strip's edge, a
// round cable's shading; that is anti-aliased enough for one sample.
void paint_cable(Image& img, const Lenses& lenses, const Cable& c) {
  const double cs = std::cos(c.angle), sn = std::sin(c.angle), half_width = 0.5 * c.width;
  auto opacity = [&](double x, double y) {
    const double dx = x - c.x, dy = y - c.y;
    const double along = std::clamp(dx * cs + dy * sn, -c.half_length, c.half_length);
    const double dist = std::hypot(dx - along * cs, dy - along * sn);
    const double t = std::clamp((half_width + 1 - dist) / 2, 0.0, 1.0);
    return t * t * (3 - 2 * t);
  };
  auto sure = [&](double x, double y, double) { return opacity(x, y) > 0 ? 1 : -1; };
  auto sample = [&](double x, double y, const cv::Vec3f& under) {
    const float a = static_cast<float>(opacity(x, y));
    return under * (1 - a) + cv::Vec3f(kCable.r, kCable.g, kCable.b) * a;
  };
  paint_object(img, lenses, c.x, c.y, c.half_length + half_width + 1, sure, sample);
}

// Light that did not go through the blur: added in image px at the image of
// the glint's point, in every tile that shows it.
void add_glint(Image& img, const Lenses& lenses, const Glint& g) {
  const double reach = 4 * g.sigma, k = -0.5 / (g.sigma * g.sigma);
  for (int cam = 0; cam < 4; ++cam) {
    const CameraTile tile = camera_tile(img.cols, img.rows, cam);
    double xd, yd;
    lenses[cam].distort(g.x, g.y, xd, yd);
    for (int y = std::max(tile.y0, static_cast<int>(std::floor(yd - reach)));
         y <= std::min(tile.y1 - 1, static_cast<int>(std::ceil(yd + reach))); ++y)
      for (int x = std::max(tile.x0, static_cast<int>(std::floor(xd - reach)));
           x <= std::min(tile.x1 - 1, static_cast<int>(std::ceil(xd + reach))); ++x) {
        const double r2 = (x - xd) * (x - xd) + (y - yd) * (y - yd);
        const float add = static_cast<float>(g.level * std::exp(k * r2));
        img(y, x) += cv::Vec3f(add, add, add);
      }
  }
}

// The floor texture as each camera shows it: sampled through the lens
// (bilinear), mirrored beyond the frame where a lens sees past its edge.
std::vector<float> imaged_floor(const SceneSpec& s, const Lenses& lenses) {
  std::vector<float> floor;
  fill_floor(floor, s.width, s.height, s.floor_level, s.floor_texture, s.seed);
  if (std::all_of(lenses.begin(), lenses.end(), [](const TileLens& l) { return l.is_identity(); }))
    return floor;
  const cv::Mat flat(s.height, s.width, CV_32F, floor.data());
  std::vector<float> out(floor);
  cv::Mat imaged(s.height, s.width, CV_32F, out.data());
  for (int k = 0; k < 4; ++k) {
    if (lenses[k].is_identity()) continue;
    const CameraTile t = camera_tile(s.width, s.height, k);
    const cv::Rect roi(t.x0, t.y0, t.x1 - t.x0, t.y1 - t.y0);
    if (roi.empty()) continue;
    cv::Mat map_x(roi.size(), CV_32F), map_y(roi.size(), CV_32F);
    for (int y = 0; y < roi.height; ++y)
      for (int x = 0; x < roi.width; ++x) {
        double ux, uy;
        lenses[k].undistort(t.x0 + x, t.y0 + y, ux, uy);
        map_x.at<float>(y, x) = static_cast<float>(ux);
        map_y.at<float>(y, x) = static_cast<float>(uy);
      }
    cv::Mat tile_out = imaged(roi);
    cv::remap(flat, tile_out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  }
  return out;
}

}  // namespace

int bayer_channel(mrt_bayer bayer, int x, int y) {
  const char* name = mrt_bayer_name(bayer);
  if (!name) name = "GRBG";
  char c = name[(y & 1) * 2 + (x & 1)];
  return c == 'R' ? 0 : c == 'G' ? 1 : 2;
}

RenderedFrame render_scene(const SceneSpec& s) {
  validate(s);
  const int w = s.width, h = s.height;
  const Lenses lenses = lenses_of(s);

  const std::vector<float> floor = imaged_floor(s, lenses);
  Image img(h, w);
  for (int y = 0; y < h; ++y) {
    const float* f = &floor[static_cast<size_t>(y) * w];
    cv::Vec3f* row = img[y];
    for (int x = 0; x < w; ++x) row[x] = {f[x], f[x], f[x]};
  }
  for (const Distractor& d : s.distractors) paint_distractor(img, lenses, d);
  for (const RobotSpec& r : s.robots) paint_marker(img, s, lenses, r);
  for (const Cable& c : s.cables) paint_cable(img, lenses, c);

  if (s.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), s.blur_sigma, s.blur_sigma, cv::BORDER_REFLECT);
  for (const Glint& g : s.glints) add_glint(img, lenses, g);

  // Lighting: a linear ramp in a seed-chosen direction, scaled so its extreme
  // over the frame is exactly +-light_gradient.
  Rng rng(s.seed ^ 0x5E5502ull);
  Rng own_noise = Rng::stream(s.noise_seed, 0x7015Eull);
  Rng& noise = s.noise_seed ? own_noise : rng;
  const double dir = rng.uniform(-M_PI, M_PI), ca = std::cos(dir), sa = std::sin(dir);
  const double norm = s.light_gradient / (std::fabs(ca) + std::fabs(sa));
  std::vector<float> lx(w), ly(h);
  for (int x = 0; x < w; ++x) lx[x] = static_cast<float>(norm * ca * (w > 1 ? 2.0 * x / (w - 1) - 1 : 0));
  for (int y = 0; y < h; ++y) ly[y] = static_cast<float>(norm * sa * (h > 1 ? 2.0 * y / (h - 1) - 1 : 0));

  int chan[2][2];
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) chan[j][i] = bayer_channel(s.bayer, i, j);
  // One factor per camera and channel; all ones but camera_gain by default,
  // which leaves the product as it was.
  float gain[4][3];
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c)
      gain[k][c] = static_cast<float>(s.camera_gain[k] * s.exposure[k] * s.white_balance[k][c]);

  RenderedFrame out;
  out.width = w;
  out.height = h;
  out.mosaic.resize(static_cast<size_t>(w) * h);
  const float sigma = static_cast<float>(s.noise_sigma);
  for (int y = 0; y < h; ++y) {
    const cv::Vec3f* row = img[y];
    uint8_t* dst = &out.mosaic[static_cast<size_t>(y) * w];
    const float* g_left = gain[y < h / 2 ? 0 : 2];
    const float* g_right = gain[y < h / 2 ? 1 : 3];
    for (int x = 0; x < w; ++x) {
      const int c = chan[y & 1][x & 1];
      float v = row[x][c] * (1.0f + lx[x] + ly[y]) * (x < w / 2 ? g_left : g_right)[c];
      if (sigma > 0) v += sigma * static_cast<float>(noise.gaussian());
      dst[x] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

}  // namespace mrt::render
