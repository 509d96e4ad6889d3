// segment_colors and debayer_rgb against the host reference (exact) and the
// debayer against OpenCV's bilinear demosaic.
#include <algorithm>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "kernel_fixture.hpp"
#include "test_images.hpp"

using namespace mrt;
using namespace mrt::test;

namespace {

const mrt_bayer kPatterns[] = {MRT_BAYER_GRBG, MRT_BAYER_RGGB, MRT_BAYER_BGGR, MRT_BAYER_GBRG};

std::vector<reference::Rgb> run_debayer(const Build &b, const std::vector<uint8_t> &mosaic,
                                        int stride, int w, int h, mrt_bayer bayer) {
  using A = cl::DebayerRgbArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(mosaic);
  cl::Buffer out = filled_buffer<cl_uchar4>(static_cast<size_t>(w) * h);
  k.set(A::mosaic, in);
  k.set(A::stride, cl_int(stride));
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::bayer, cl_int(bayer));
  k.set(A::rgb, out);
  launch_pixels(b.tuning, k.get(), w, h);
  auto px = download<cl_uchar4>(out, static_cast<size_t>(w) * h);
  std::vector<reference::Rgb> rgb;
  for (const cl_uchar4 &p : px) rgb.push_back({p.s[0], p.s[1], p.s[2]});
  return rgb;
}

std::vector<uint8_t> run_segment(const Build &b, const std::vector<uint8_t> &mosaic, int stride,
                                 int w, int h, mrt_bayer bayer, int step,
                                 const mrt_hsv_range ranges[2], int num_colors,
                                 const decode::WhiteBalance *wb = nullptr) {
  int ow = w / step, oh = h / step;
  using A = cl::SegmentColorsArg;
  cl::TypedKernel<A> k(b.program);
  cl::Buffer in = upload(mosaic);
  cl::Buffer out = filled_buffer<cl_uchar>(static_cast<size_t>(ow) * oh);
  const int bw = int(b.tuning.pixel_vec), bh = int(b.tuning.pixel_rows);
  const size_t blocks = size_t((ow + bw - 1) / bw) * size_t((oh + bh - 1) / bh);
  cl::Buffer flags = filled_buffer<cl_uchar>(blocks);
  k.set(A::mosaic, in);
  k.set(A::stride, cl_int(stride));
  k.set(A::width, cl_int(w));
  k.set(A::height, cl_int(h));
  k.set(A::bayer, cl_int(bayer));
  k.set(A::step, cl_int(step));
  k.set(A::out_width, cl_int(ow));
  k.set(A::out_height, cl_int(oh));
  k.set(A::range0_lo, pack_lo(ranges[0]));
  k.set(A::range0_hi, pack_hi(ranges[0]));
  k.set(A::range1_lo, pack_lo(ranges[1]));
  k.set(A::range1_hi, pack_hi(ranges[1]));
  k.set(A::num_colors, cl_int(num_colors));
  k.set(A::mask, out);
  k.set(A::flags, flags);
  const cl::Buffer gains = bind_white_balance(k, wb ? *wb : no_white_balance(w, h));
  launch_pixels(b.tuning, k.get(), ow, oh);
  std::vector<uint8_t> mask = download<uint8_t>(out, static_cast<size_t>(ow) * oh);
  // The block map Sobel skips by: set exactly where the mask has a pixel.
  std::vector<uint8_t> got = download<uint8_t>(flags, blocks);
  for (auto &v : got) v = v != 0;
  CHECK(got == reference::block_map(mask, ow, oh, bw, bh));
  return mask;
}

// Index of the first differing pixel, -1 when the images are equal.
long first_mismatch(const std::vector<reference::Rgb> &a, const std::vector<reference::Rgb> &b) {
  if (a.size() != b.size()) return 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].r != b[i].r || a[i].g != b[i].g || a[i].b != b[i].b) return static_cast<long>(i);
  return -1;
}

// OpenCV names a pattern by the second row's second and third pixels.
int opencv_code(mrt_bayer bayer) {
  switch (bayer) {
    case MRT_BAYER_GRBG:
      return cv::COLOR_BayerGB2RGB;
    case MRT_BAYER_RGGB:
      return cv::COLOR_BayerBG2RGB;
    case MRT_BAYER_BGGR:
      return cv::COLOR_BayerRG2RGB;
    case MRT_BAYER_GBRG:
      return cv::COLOR_BayerGR2RGB;
  }
  return -1;
}

// A range whose bounds sit exactly on HSV values present in the image, so
// that the inclusive ends and the hue wrap are exercised.
mrt_hsv_range range_on_values(const std::vector<reference::Rgb> &rgb, std::mt19937 &rng,
                              bool wrapped) {
  std::uniform_int_distribution<size_t> pick(0, rgb.size() - 1);
  reference::Hsv a = reference::rgb_to_hsv(rgb[pick(rng)]);
  reference::Hsv b = reference::rgb_to_hsv(rgb[pick(rng)]);
  auto lo_hi = [](int p, int q) { return std::make_pair(std::min(p, q), std::max(p, q)); };
  auto [s_lo, s_hi] = lo_hi(a.s, b.s);
  auto [v_lo, v_hi] = lo_hi(a.v, b.v);
  auto [h_lo, h_hi] = lo_hi(a.h, b.h);
  if (wrapped && h_lo < h_hi) std::swap(h_lo, h_hi);
  mrt_hsv_range r;
  r.h_low = static_cast<uint8_t>(h_lo);
  r.h_high = static_cast<uint8_t>(h_hi);
  r.s_low = static_cast<uint8_t>(s_lo / 2);  // wider S and V keep many pixels in
  r.s_high = static_cast<uint8_t>(std::max(s_hi, 200));
  r.v_low = static_cast<uint8_t>(v_lo / 2);
  r.v_high = static_cast<uint8_t>(std::max(v_hi, 200));
  return r;
}

// The reference's form of a white balance.
reference::RegionGains reference_gains(const decode::WhiteBalance &wb) {
  reference::RegionGains g;
  g.cols = wb.grid.cols;
  g.rows = wb.grid.rows;
  g.region_width = wb.grid.region_width;
  g.region_height = wb.grid.region_height;
  for (const decode::ChannelGains &c : wb.gains) g.gains.push_back({c.r, c.g, c.b});
  return g;
}

// A cols x rows white balance over w x h with gains drawn from lo..hi (of 1).
decode::WhiteBalance random_white_balance(int w, int h, int cols, int rows, double lo, double hi,
                                          std::mt19937 &rng) {
  decode::WhiteBalance wb;
  wb.grid = decode::make_region_grid(w, h, cols, rows);
  std::uniform_int_distribution<int> gain(int(lo * decode::kGainOne), int(hi * decode::kGainOne));
  for (int i = 0; i < wb.grid.count(); ++i) wb.gains.push_back({gain(rng), gain(rng), gain(rng)});
  return wb;
}

}  // namespace

TEST_CASE("debayer_rgb equals the reference everywhere, borders included", "[kernels][segment]") {
  const int w = 130, h = 66, stride = 137;
  for (mrt_bayer bayer : kPatterns) {
    INFO("bayer " << mrt_bayer_name(bayer));
    auto random = random_bytes(static_cast<size_t>(stride) * h, 11 + bayer);
    auto rings = mosaic(ring_image(w, h, some_rings(w, h, 13, 3), 4), w, h, stride, bayer, 5);
    for (const auto *m : {&random, &rings}) {
      auto want = reference::debayer(*m, stride, w, h, bayer);
      for (const Build &b : builds()) {
        long bad = first_mismatch(run_debayer(b, *m, stride, w, h, bayer), want);
        INFO(b.name << ": first mismatch at x=" << bad % w << " y=" << bad / w);
        CHECK(bad == -1);
      }
    }
  }
}

TEST_CASE("debayer_rgb equals OpenCV's bilinear demosaic inside the frame", "[kernels][segment]") {
  const int w = 130, h = 66;
  for (mrt_bayer bayer : kPatterns) {
    INFO("bayer " << mrt_bayer_name(bayer));
    auto m = random_bytes(static_cast<size_t>(w) * h, 21 + bayer);
    auto got = run_debayer(builds()[0], m, w, w, h, bayer);
    cv::Mat raw(h, w, CV_8UC1, m.data()), rgb;
    cv::cvtColor(raw, rgb, opencv_code(bayer));
    // OpenCV fills the outermost pixels its own way; compare inside them.
    int mismatches = 0;
    for (int y = 1; y < h - 1; ++y)
      for (int x = 1; x < w - 1; ++x) {
        const cv::Vec3b &c = rgb.at<cv::Vec3b>(y, x);
        const reference::Rgb &g = got[static_cast<size_t>(y) * w + x];
        mismatches += g.r != c[0] || g.g != c[1] || g.b != c[2];
      }
    CHECK(mismatches == 0);
  }
}

TEST_CASE("reference HSV follows OpenCV's 8-bit convention", "[kernels][segment][reference]") {
  // OpenCV's table-based 12-bit fixed point lands one off exact rounding on
  // about 2 % of random colours (H and S); V and the convention (scales, hue
  // origin, wrap, tie order) must agree.
  auto bytes = random_bytes(3 * 20000, 7);
  cv::Mat rgb(1, 20000, CV_8UC3, bytes.data()), hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  int exact_h = 0, exact_s = 0, max_diff = 0, v_mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    reference::Hsv r = reference::rgb_to_hsv({bytes[3 * i], bytes[3 * i + 1], bytes[3 * i + 2]});
    const cv::Vec3b &c = hsv.at<cv::Vec3b>(0, i);
    int dh = std::abs(r.h - c[0]);
    dh = std::min(dh, 180 - dh);
    max_diff = std::max({max_diff, dh, std::abs(r.s - c[1])});
    exact_h += dh == 0;
    exact_s += r.s == c[1];
    v_mismatches += r.v != c[2];
  }
  CHECK(v_mismatches == 0);
  CHECK(max_diff <= 1);
  CHECK(exact_h >= 19000);
  CHECK(exact_s >= 19000);
}

TEST_CASE("segment_colors equals the reference", "[kernels][segment]") {
  struct Size {
    int w, h, stride;
  };
  // Odd sizes too: the kernel must not rely on the tracker's even frames.
  const Size sizes[] = {{130, 66, 130}, {130, 66, 141}, {34, 18, 40}, {131, 67, 131}};
  const mrt_hsv_range red_blue[2] = {kRed, kBlue};
  for (const Size &sz : sizes)
    for (mrt_bayer bayer : kPatterns)
      for (int step : {1, 2})
        for (int num_colors : {1, 2}) {
          INFO(sz.w << "x" << sz.h << " stride " << sz.stride << " bayer " << mrt_bayer_name(bayer)
                    << " step " << step << " colours " << num_colors);
          auto img = ring_image(sz.w, sz.h, some_rings(sz.w, sz.h, 13, bayer), 9);
          auto rings = mosaic(img, sz.w, sz.h, sz.stride, bayer, 10);
          auto want =
              reference::segment(rings, sz.stride, sz.w, sz.h, bayer, step, red_blue, num_colors);
          for (const Build &b : builds()) {
            INFO(b.name);
            CHECK(run_segment(b, rings, sz.stride, sz.w, sz.h, bayer, step, red_blue, num_colors) ==
                  want);
          }
          // Both colours really occur, so the test is not vacuous.
          int found = 0;
          for (uint8_t b : want) found |= b;
          CHECK(found == (num_colors == 2 ? 3 : 1));

          auto random = random_bytes(static_cast<size_t>(sz.stride) * sz.h, 12 + step);
          CHECK(run_segment(builds()[0], random, sz.stride, sz.w, sz.h, bayer, step, red_blue,
                            num_colors) == reference::segment(random, sz.stride, sz.w, sz.h, bayer,
                                                              step, red_blue, num_colors));
        }
}

TEST_CASE("segment_colors matches at range bounds, wrapped or not", "[kernels][segment]") {
  const int w = 130, h = 66;
  std::mt19937 rng(77);
  for (mrt_bayer bayer : kPatterns) {
    auto m = random_bytes(static_cast<size_t>(w) * h, 30 + bayer);
    auto rgb = reference::debayer(m, w, w, h, bayer);
    for (int trial = 0; trial < 12; ++trial) {
      mrt_hsv_range ranges[2] = {range_on_values(rgb, rng, trial % 2 == 0),
                                 range_on_values(rgb, rng, trial % 3 == 0)};
      INFO("bayer " << mrt_bayer_name(bayer) << " trial " << trial << " h0 " << int(ranges[0].h_low)
                    << ".." << int(ranges[0].h_high));
      for (int step : {1, 2}) {
        auto want = reference::segment(m, w, w, h, bayer, step, ranges, 2);
        CHECK(run_segment(builds()[0], m, w, w, h, bayer, step, ranges, 2) == want);
      }
    }
  }
}

TEST_CASE("segment_colors covers the corners of the HSV box", "[kernels][segment]") {
  // Grey (S = 0, H = 0), black (V = 0) and saturated colours with full-range
  // and degenerate boxes.
  const int w = 64, h = 32;
  auto m = random_bytes(static_cast<size_t>(w) * h, 41);
  for (int i = 0; i < w * h; i += 3) m[i] = 0;  // dark and black areas
  for (int i = 0; i < w * 4; ++i) m[i] = 128;   // a flat grey band
  const mrt_hsv_range boxes[][2] = {
      {{0, 179, 0, 255, 0, 255}, {0, 0, 0, 0, 0, 0}},        // all; only H=S=V=0
      {{0, 0, 0, 0, 0, 255}, {179, 0, 0, 255, 0, 255}},      // greys; wrap 179..0
      {{90, 90, 255, 255, 0, 255}, {1, 0, 1, 255, 1, 255}},  // one hue; wrap 1..0 = all
  };
  for (const auto &b : boxes)
    for (mrt_bayer bayer : kPatterns)
      for (int step : {1, 2}) {
        auto want = reference::segment(m, w, w, h, bayer, step, b, 2);
        for (const Build &build : builds()) {
          INFO(build.name);
          CHECK(run_segment(build, m, w, w, h, bayer, step, b, 2) == want);
        }
      }
}

TEST_CASE("segment_colors balances each region by its own gains, as the reference does", "[kernels][segment][white-balance]") {
  // 2 x 2 and 3 x 1 grids (regions of 128 and 64 px: whole items on every
  // build), gains from 0.5 to 2 so that rings leave and enter the ranges,
  // on rings and on random bytes (the pre-test must never drop a pixel the
  // balanced colour puts in range).
  const int w = 192, h = 130;
  const mrt_hsv_range red_blue[2] = {kRed, kBlue};
  std::mt19937 rng(5);
  for (mrt_bayer bayer : kPatterns)
    for (int step : {1, 2})
      for (auto [cols, rows] : {std::pair{2, 2}, std::pair{3, 1}}) {
        INFO("bayer " << mrt_bayer_name(bayer) << " step " << step << " grid " << cols << "x" << rows);
        const decode::WhiteBalance wb = random_white_balance(w, h, cols, rows, 0.5, 2.0, rng);
        const reference::RegionGains ref = reference_gains(wb);
        auto rings = mosaic(ring_image(w, h, some_rings(w, h, 13, bayer + 3), 9), w, h, w, bayer, 10);
        auto random = random_bytes(static_cast<size_t>(w) * h, 50 + bayer);
        for (const auto *m : {&rings, &random}) {
          auto want = reference::segment(*m, w, w, h, bayer, step, red_blue, 2, &ref);
          for (const Build &b : builds()) {
            INFO(b.name);
            CHECK(run_segment(b, *m, w, w, h, bayer, step, red_blue, 2, &wb) == want);
          }
        }
      }
}

TEST_CASE("segment_colors' pre-test keeps every pale pixel the ranges take", "[kernels][segment][white-balance]") {
  // Where the pre-test decides: floor of every brightness with small
  // per-byte noise, and faint tints whose saturation sits at the ranges'
  // s_low (the spread a window needs grows with its brightness). Ranges
  // with s_low from 0 to 255 and V from dark to bright, with and without
  // white balance gains: the mask is the reference's exactly.
  const int w = 192, h = 130;
  std::mt19937 rng(91);
  std::vector<uint8_t> pale(static_cast<size_t>(w) * h);
  std::uniform_int_distribution<int> noise(-6, 6), tint(0, 40);
  for (int y = 0; y < h; ++y) {
    const int base = 2 * y;  // 0 .. 258, clipped
    const int t = (y / 8) % 2 ? tint(rng) : 0;  // tinted bands between plain ones
    for (int x = 0; x < w; ++x) {
      const int tinted = (x + y) % 2 ? t : 0;  // one Bayer colour of two lifted
      pale[size_t(y) * w + x] = uint8_t(std::clamp(base + tinted + noise(rng), 0, 255));
    }
  }
  const uint8_t s_lows[] = {0, 1, 20, 70, 135, 255};
  const uint8_t v_lows[] = {0, 40, 128};
  for (mrt_bayer bayer : kPatterns)
    for (uint8_t s_low : s_lows)
      for (uint8_t v_low : v_lows)
        for (int step : {1, 2}) {
          INFO("bayer " << mrt_bayer_name(bayer) << " s_low " << int(s_low) << " v_low " << int(v_low) << " step "
                        << step);
          const mrt_hsv_range ranges[2] = {{0, 179, s_low, 255, v_low, 255},
                                           {100, 20, uint8_t(std::min(255, s_low + 10)), 255, 20, 255}};
          for (int num_colors : {1, 2}) {
            auto want = reference::segment(pale, w, w, h, bayer, step, ranges, num_colors);
            CHECK(run_segment(builds()[0], pale, w, w, h, bayer, step, ranges, num_colors) == want);
          }
          const decode::WhiteBalance wb = random_white_balance(w, h, 3, 1, 0.7, 1.4, rng);
          const reference::RegionGains ref = reference_gains(wb);
          CHECK(run_segment(builds()[0], pale, w, w, h, bayer, step, ranges, 2, &wb) ==
                reference::segment(pale, w, w, h, bayer, step, ranges, 2, &ref));
        }
}

TEST_CASE("segment_colors with gains 1 in every region is the unbalanced mask", "[kernels][segment][white-balance]") {
  const int w = 130, h = 66;
  const mrt_hsv_range red_blue[2] = {kRed, kBlue};
  decode::WhiteBalance ones;
  ones.grid = decode::make_region_grid(w, h, 2, 2);
  ones.gains.resize(size_t(ones.grid.count()));
  for (mrt_bayer bayer : kPatterns)
    for (int step : {1, 2}) {
      auto rings = mosaic(ring_image(w, h, some_rings(w, h, 13, bayer), 9), w, h, w, bayer, 10);
      auto want = reference::segment(rings, w, w, h, bayer, step, red_blue, 2);
      for (const Build &b : builds()) {
        INFO(b.name << " bayer " << mrt_bayer_name(bayer) << " step " << step);
        CHECK(run_segment(b, rings, w, w, h, bayer, step, red_blue, 2, &ones) == want);
      }
    }
}

TEST_CASE("a camera's red gain turns its floor red, its white balance gains clean it",
          "[kernels][segment][white-balance]") {
  // The test image through a camera with R x 1.35 (issue 11's white
  // balance error): the grey-brown floor passes the red range. Balanced
  // with the inverse gain (as grey_world_gains measures it), the mask is
  // nearly the untinted image's again: the ring's red clipped at 255 in the
  // camera and comes back darker (189), so its blurred edge pixels drop out.
  const int w = 128, h = 128;
  const mrt_hsv_range red_blue[2] = {kRed, kBlue};
  const double red_gain = 1.35;
  auto img = ring_image(w, h, some_rings(w, h, 13, 2), 9);
  auto tinted = img;
  for (reference::Rgb &c : tinted) c.r = std::min(255, int(c.r * red_gain + 0.5));
  auto count_red = [](const std::vector<uint8_t> &mask) {
    return long(std::count_if(mask.begin(), mask.end(), [](uint8_t b) { return b & 1; }));
  };
  const Build &b = builds()[0];
  const long clean = count_red(run_segment(b, mosaic(img, w, h, w, MRT_BAYER_GRBG, 10), w, w, h, MRT_BAYER_GRBG,
                                           1, red_blue, 1));
  const auto raw = mosaic(tinted, w, h, w, MRT_BAYER_GRBG, 10);
  const long unbalanced = count_red(run_segment(b, raw, w, w, h, MRT_BAYER_GRBG, 1, red_blue, 1));
  decode::WhiteBalance wb = no_white_balance(w, h);
  wb.gains[0].r = int(decode::kGainOne / red_gain + 0.5);
  const long balanced = count_red(run_segment(b, raw, w, w, h, MRT_BAYER_GRBG, 1, red_blue, 1, &wb));
  INFO("red pixels: clean " << clean << ", tinted " << unbalanced << ", balanced " << balanced);
  CHECK(unbalanced > 3 * clean);
  CHECK(balanced <= clean + clean / 20);
  CHECK(balanced >= clean - clean / 5);
}
