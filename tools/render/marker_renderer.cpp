#include "marker_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "distractor_shape.hpp"
#include "floor_texture.hpp"
#include "rng.hpp"

namespace mrt::render {
namespace {

// 4x4 samples per pixel: edge levels in 1/16 steps, finer than the noise.
constexpr int kSuper = 4;

void validate(const SceneSpec& s) {
  auto bad = [](const std::string& why) { throw std::invalid_argument("render: " + why); };
  if (s.width < 1 || s.height < 1 || s.width > 32768 || s.height > 32768)
    bad("width and height must be 1..32768");
  if (!mrt_bayer_name(s.bayer)) bad("invalid Bayer pattern");
  if (!(s.radius_px > 0 && s.radius_px <= 10000)) bad("radius must be positive");
  if (!(s.noise_sigma >= 0 && s.noise_sigma <= 255)) bad("noise sigma must be 0..255");
  if (!(s.blur_sigma >= 0 && s.blur_sigma <= 50)) bad("blur sigma must be 0..50");
  if (!(s.light_gradient >= 0 && s.light_gradient < 1)) bad("light gradient must be in [0, 1)");
  if (!std::isfinite(s.floor_level) || !std::isfinite(s.floor_texture)) bad("floor must be finite");
  for (double g : s.camera_gain)
    if (!(g >= 0 && g <= 16)) bad("camera gains must be 0..16");
  for (const RobotSpec& r : s.robots)
    if (r.id < 0 || r.id > 63 || !std::isfinite(r.x) || !std::isfinite(r.y) ||
        !std::isfinite(r.heading))
      bad("robot with id outside 0..63 or a non-finite pose");
}

using Image = cv::Mat_<cv::Vec3f>;  // R, G, B in sRGB levels 0..255

// Blends `colour_at(x, y, rgb)` (false = leave the pixel) over the pixels of
// the box, averaging kSuper^2 samples per pixel. `sure` says whether a pixel
// centre is certainly all inside (+1), all outside (-1) or unsure (0), which
// keeps supersampling to the edges.
template <class Sure, class Colour>
void paint_box(Image& img, double cx, double cy, double half, Sure sure, Colour colour_at) {
  const int x0 = std::max(0, static_cast<int>(std::floor(cx - half - 1)));
  const int x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(cx + half + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - half - 1)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(cy + half + 1)));
  Rgb c{};
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      int s = sure(x, y);
      if (s < 0) continue;
      cv::Vec3f& px = img(y, x);
      if (s > 0 && colour_at(x, y, c)) {
        px = {c.r, c.g, c.b};
        continue;
      }
      cv::Vec3f acc(0, 0, 0);
      for (int j = 0; j < kSuper; ++j)
        for (int i = 0; i < kSuper; ++i) {
          double sx = x + (i + 0.5) / kSuper - 0.5, sy = y + (j + 0.5) / kSuper - 0.5;
          acc += colour_at(sx, sy, c) ? cv::Vec3f(c.r, c.g, c.b) : px;
        }
      px = acc * (1.0f / (kSuper * kSuper));
    }
}

void paint_distractor(Image& img, const Distractor& d) {
  const Rgb colour{static_cast<float>(d.r), static_cast<float>(d.g), static_cast<float>(d.b_)};
  // Half a pixel diagonal: beyond it the whole pixel is on one side.
  auto sure = [&](double x, double y) {
    double dist = distractor_distance(d, x, y);
    return dist < -0.75 ? 1 : dist > 0.75 ? -1 : 0;
  };
  auto colour_at = [&](double x, double y, Rgb& c) {
    if (distractor_distance(d, x, y) > 0) return false;
    c = colour;
    return true;
  };
  paint_box(img, d.x, d.y, distractor_extent(d), sure, colour_at);
}

void paint_marker(Image& img, const RobotSpec& r, double radius) {
  const double cs = std::cos(r.heading), sn = std::sin(r.heading), inv = 1.0 / radius;
  auto to_marker = [&](double x, double y, double& u, double& v) {
    double dx = (x - r.x) * inv, dy = (y - r.y) * inv;
    u = dx * cs + dy * sn;
    v = -dx * sn + dy * cs;
  };
  // Only "outside" can be decided from the centre: inner parts are too thin
  // to skip supersampling safely.
  const double reach = 1.0 + 0.75 * inv;
  auto sure = [&](double x, double y) {
    double u, v;
    to_marker(x, y, u, v);
    return u * u + v * v > reach * reach ? -1 : 0;
  };
  auto colour_at = [&](double x, double y, Rgb& c) {
    double u, v;
    to_marker(x, y, u, v);
    return marker_part_colour(marker_part_at(u, v, r.id), r.color, c);
  };
  paint_box(img, r.x, r.y, radius, sure, colour_at);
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

  std::vector<float> floor;
  fill_floor(floor, w, h, s.floor_level, s.floor_texture, s.seed);
  Image img(h, w);
  for (int y = 0; y < h; ++y) {
    const float* f = &floor[static_cast<size_t>(y) * w];
    cv::Vec3f* row = img[y];
    for (int x = 0; x < w; ++x) row[x] = {f[x], f[x], f[x]};
  }
  for (const Distractor& d : s.distractors) paint_distractor(img, d);
  for (const RobotSpec& r : s.robots) paint_marker(img, r, s.radius_px);

  if (s.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), s.blur_sigma, s.blur_sigma, cv::BORDER_REFLECT);

  // Lighting: a linear ramp in a seed-chosen direction, scaled so its extreme
  // over the frame is exactly +-light_gradient.
  Rng rng(s.seed ^ 0x5E5502ull);
  const double dir = rng.uniform(-M_PI, M_PI), ca = std::cos(dir), sa = std::sin(dir);
  const double norm = s.light_gradient / (std::fabs(ca) + std::fabs(sa));
  std::vector<float> lx(w), ly(h);
  for (int x = 0; x < w; ++x) lx[x] = static_cast<float>(norm * ca * (w > 1 ? 2.0 * x / (w - 1) - 1 : 0));
  for (int y = 0; y < h; ++y) ly[y] = static_cast<float>(norm * sa * (h > 1 ? 2.0 * y / (h - 1) - 1 : 0));

  int chan[2][2];
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) chan[j][i] = bayer_channel(s.bayer, i, j);

  RenderedFrame out;
  out.width = w;
  out.height = h;
  out.mosaic.resize(static_cast<size_t>(w) * h);
  const float sigma = static_cast<float>(s.noise_sigma);
  for (int y = 0; y < h; ++y) {
    const cv::Vec3f* row = img[y];
    uint8_t* dst = &out.mosaic[static_cast<size_t>(y) * w];
    const float g_left = static_cast<float>(s.camera_gain[y < h / 2 ? 0 : 2]);
    const float g_right = static_cast<float>(s.camera_gain[y < h / 2 ? 1 : 3]);
    for (int x = 0; x < w; ++x) {
      float v = row[x][chan[y & 1][x & 1]] * (1.0f + lx[x] + ly[y]) * (x < w / 2 ? g_left : g_right);
      if (sigma > 0) v += sigma * static_cast<float>(rng.gaussian());
      dst[x] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

}  // namespace mrt::render
