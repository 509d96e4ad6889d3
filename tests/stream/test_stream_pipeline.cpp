// The streaming (FPGA) form, emulated over buffers on PoCL, against the
// NDRange form on rendered frames: masks, edges, score maps and candidate
// sets must be identical, band by band including each band's halo rows,
// at both scales, with 1, 2 and 4 streams, both colours and both Sobel norms,
// on a rendered arena and on sensor noise (which sets mask and edge bits on
// every frame border, where the windows mirror and clamp) in all four Bayer
// layouts.
#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include "api/params.hpp"
#include "cl/cl_handles.hpp"
#include "detect/detection_pipeline.hpp"
#include "marker_renderer.hpp"
#include "stream_runner.hpp"

using mrt::detect::RawCandidate;

namespace {

std::vector<uint8_t> read_buffer(cl_command_queue q, cl_mem b, size_t bytes) {
  std::vector<uint8_t> out(bytes);
  mrt::cl::cl_check(clEnqueueReadBuffer(q, b, CL_TRUE, 0, bytes, out.data(), 0, nullptr, nullptr), "read");
  return out;
}

// "x X y Y" of byte i of rows from y0 on, for failure messages.
std::string where(long i, size_t gw, int y0) {
  if (i < 0) return "none";
  return "x " + std::to_string(i % long(gw)) + " y " + std::to_string(y0 + i / long(gw));
}

// Index of the first differing byte of a and b[offset ...], or -1.
long first_mismatch(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, size_t offset) {
  for (size_t i = 0; i < a.size(); ++i)
    if (offset + i >= b.size() || a[i] != b[offset + i]) return long(i);
  return -1;
}

void sort_candidates(std::vector<RawCandidate> &c) {
  std::sort(c.begin(), c.end(), [](const RawCandidate &a, const RawCandidate &b) {
    return std::tie(a.color, a.y, a.x, a.score) < std::tie(b.color, b.y, b.x, b.score);
  });
}

bool same(const RawCandidate &a, const RawCandidate &b) {
  return a.x == b.x && a.y == b.y && a.score == b.score && a.color == b.color;
}

mrt::render::RenderedFrame render(int w, int h, int robots, uint64_t seed, mrt_bayer &bayer) {
  mrt::render::LayoutSpec l;
  l.width = w;
  l.height = h;
  l.robots = robots;
  l.seed = seed;
  l.blue_fraction = 0.5;
  mrt::render::SceneSpec scene = mrt::render::random_scene(l);
  scene.seed = seed;
  bayer = scene.bayer;
  return mrt::render::render_scene(scene);
}

std::vector<uint8_t> noise(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<uint8_t> out(size_t(w) * size_t(h));
  for (auto &v : out) v = uint8_t(byte(rng));
  return out;
}

}  // namespace

TEST_CASE("the emulated streaming form gives the NDRange form's images and candidates", "[stream]") {
  struct Case {
    int downscale, streams, exact;
    mrt_bayer noise_bayer;
  };
  const Case cases[] = {{1, 1, 0, MRT_BAYER_GRBG}, {1, 4, 1, MRT_BAYER_RGGB}, {0, 2, 0, MRT_BAYER_BGGR},
                        {0, 4, 0, MRT_BAYER_GBRG}};
  mrt_bayer rendered_bayer = MRT_BAYER_GRBG;
  const mrt::render::RenderedFrame rendered = render(448, 320, 14, 7, rendered_bayer);
  const std::vector<uint8_t> sensor_noise = noise(rendered.width, rendered.height, 5);

  for (const Case &c : cases) for (const bool is_noise : {false, true}) {
    DYNAMIC_SECTION("downscale " << c.downscale << ", " << c.streams << " streams, exact " << c.exact
                                 << (is_noise ? ", noise" : ", rendered")) {
      const std::vector<uint8_t> &mosaic = is_noise ? sensor_noise : rendered.mosaic;
      mrt_params p;
      mrt_params_default(&p);
      p.width = rendered.width;
      p.height = rendered.height;
      p.bayer = is_noise ? c.noise_bayer : rendered_bayer;
      p.num_colors = 2;
      p.downscale = c.downscale;
      p.sobel_exact = c.exact;
      const mrt::detect::DetectionConfig cfg = mrt::detection_config(p);
      auto rt = mrt::cl::Runtime::create("pocl", mrt::cl::emulated_stream_options(cfg, c.streams));

      // The NDRange form, as the tracker runs it.
      mrt::detect::DetectionPipeline nd(*rt, cfg);
      nd.upload_frame(mosaic.data(), size_t(p.width), mosaic.size());
      std::vector<RawCandidate> nd_candidates;
      uint32_t nd_total = 0;
      mrt::detect::DeviceTimes times;
      nd.run(nd_candidates, nd_total, times);
      const size_t gw = size_t(cfg.grid_width()), grid = gw * size_t(cfg.grid_height());
      const auto mask = read_buffer(nd.queue(), nd.mask_buffer(), grid);
      const auto edges = read_buffer(nd.queue(), nd.edge_buffer(), grid);
      const auto scores = read_buffer(nd.queue(), nd.score_buffer(), grid * 2);
      // Not a vacuous comparison: both colours are in the mask and both
      // find candidates.
      REQUIRE(std::count(mask.begin(), mask.end(), 1) > 100);
      REQUIRE(std::count(mask.begin(), mask.end(), 2) > 100);
      REQUIRE(std::count_if(nd_candidates.begin(), nd_candidates.end(), [](auto &r) { return r.color == 1; }) > 0);
      REQUIRE(std::count_if(nd_candidates.begin(), nd_candidates.end(), [](auto &r) { return r.color == 0; }) > 0);
      if (is_noise) {
        // Colour and edges on all four borders.
        const size_t gh = size_t(cfg.grid_height());
        size_t border_mask = 0, border_edges = 0;
        for (size_t x = 0; x < gw; ++x) {
          border_mask += (mask[x] != 0) + (mask[(gh - 1) * gw + x] != 0);
          border_edges += (edges[x] != 0) + (edges[(gh - 1) * gw + x] != 0);
        }
        for (size_t y = 0; y < gh; ++y) {
          border_mask += (mask[y * gw] != 0) + (mask[y * gw + gw - 1] != 0);
          border_edges += (edges[y * gw] != 0) + (edges[y * gw + gw - 1] != 0);
        }
        REQUIRE(border_mask > 50);
        REQUIRE(border_edges > 50);
      }

      const mrt::test::StreamRun run = mrt::test::run_stream(*rt, cfg, mosaic);
      const auto &bands = run.bands;
      REQUIRE(bands.size() == size_t(c.streams));
      std::vector<RawCandidate> st_candidates;
      uint32_t st_total = 0;
      for (size_t b = 0; b < bands.size(); ++b) {
        const auto &o = bands[b];
        INFO("band " << b << " of " << bands.size() << ": score rows " << o.rows.g0 << ".." << o.rows.g1);
        const long m = first_mismatch(o.mask, mask, size_t(o.rows.m0) * gw);
        INFO("first mask mismatch: " << where(m, gw, o.rows.m0));
        CHECK(m == -1);
        const long e = first_mismatch(o.edges, edges, size_t(o.rows.e0) * gw);
        INFO("first edge mismatch: " << where(e, gw, o.rows.e0));
        CHECK(e == -1);
        // The stream interleaves the colours; the NDRange map has planes.
        std::vector<uint8_t> plane0, plane1;
        for (size_t i = 0; i < o.scores.size(); i += 2) plane0.push_back(o.scores[i]), plane1.push_back(o.scores[i + 1]);
        CHECK(first_mismatch(plane0, scores, size_t(o.rows.g0) * gw) == -1);
        CHECK(first_mismatch(plane1, scores, grid + size_t(o.rows.g0) * gw) == -1);
        st_candidates.insert(st_candidates.end(), o.candidates.begin(), o.candidates.end());
        st_total += o.found;
      }
      CHECK(st_total == nd_total);
      // The tracker's list: every band's candidates, the same total.
      CHECK(run.total == nd_total);
      std::vector<RawCandidate> merged = run.merged;
      sort_candidates(merged);
      sort_candidates(nd_candidates);
      sort_candidates(st_candidates);
      REQUIRE(st_candidates.size() == nd_candidates.size());
      for (size_t i = 0; i < nd_candidates.size(); ++i) {
        INFO("candidate " << i);
        REQUIRE(same(st_candidates[i], nd_candidates[i]));
      }
      REQUIRE(merged.size() == nd_candidates.size());
      for (size_t i = 0; i < nd_candidates.size(); ++i) {
        INFO("merged candidate " << i);
        REQUIRE(same(merged[i], nd_candidates[i]));
      }
    }
  }
}
