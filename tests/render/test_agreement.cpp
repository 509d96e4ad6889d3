// Our renderer against the independent one that made shared/testdata: at
// pixels deep inside each marker part both mosaics must fall in the same
// class. This pins heading, y-down, handedness, barcode bit order and Bayer
// phase to what the other renderer (and so the tracker's test data) uses.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "marker_renderer.hpp"
#include "pgm_io.hpp"
#include "scene_truth.hpp"
#include "test_util.hpp"
#include "truth_json.hpp"

using namespace mrt::render;

namespace {

// Barcode cells are kept apart from disc and pentagon so that a barcode
// mistake is not drowned by the many pixels that are right anyway.
enum PartClass { RingC, WhiteC, BlackC, Bit0C, Bit1C, NClasses };
const char* const kClassNames[] = {"ring", "disc", "pentagon", "bit-0 cell", "bit-1 cell"};

PartClass class_of(MarkerPart p) {
  switch (p) {
    case MarkerPart::Ring: return RingC;
    case MarkerPart::Disc: return WhiteC;
    case MarkerPart::CellWhite: return Bit0C;
    case MarkerPart::CellBlack: return Bit1C;
    default: return BlackC;
  }
}

// Bright/dark at the threshold halfway between the marker's dark (25-40)
// and bright (220-235) levels; the floor (~90) never gets probed.
bool bright(uint8_t v) { return v >= 128; }

// What the sample's channel should show for the part: the ring is bright in
// its own colour's channel only.
bool expected_bright(PartClass c, int channel, mrt_color color) {
  if (c == RingC) return channel == (color == MRT_COLOR_BLUE ? 2 : 0);
  return c == WhiteC || c == Bit0C;
}

struct Tally {
  long probes[NClasses] = {}, agree[NClasses] = {}, ours_ok[NClasses] = {}, theirs_ok[NClasses] = {};
};

// Compares `ours` with the shared frame at every deep pixel of every marker.
void tally_frame(const mrt::tools::Truth& truth, const mrt::tools::GrayImage& theirs,
                 const RenderedFrame& ours, Tally& t) {
  const double R = truth.radius_px;
  // A pixel is probed when everything within 0.6 px of its centre lies in
  // one part: blur (ours 0.7 px, theirs unknown) then leaves it on its side
  // of the threshold.
  const double margin = 0.6 / R;
  for (const auto& rb : truth.robots)
    for (int y = static_cast<int>(rb.y - R) - 1; y <= static_cast<int>(rb.y + R) + 1; ++y)
      for (int x = static_cast<int>(rb.x - R) - 1; x <= static_cast<int>(rb.x + R) + 1; ++x) {
        if (x < 0 || y < 0 || x >= truth.width || y >= truth.height) continue;
        double u, v;
        image_to_marker(rb.x, rb.y, rb.heading, R, x, y, u, v);
        MarkerPart part = marker_part_at(u, v, rb.id);
        if (part == MarkerPart::Outside || !marker_point_is_deep(u, v, rb.id, margin)) continue;
        PartClass c = class_of(part);
        bool want = expected_bright(c, bayer_channel(truth.bayer, x, y), rb.color);
        bool b_ours = bright(ours.mosaic[y * ours.width + x]);
        bool b_theirs = bright(theirs.pixels[y * theirs.width + x]);
        ++t.probes[c];
        t.agree[c] += b_ours == b_theirs;
        t.ours_ok[c] += b_ours == want;
        t.theirs_ok[c] += b_theirs == want;
      }
}

bool load_frame(const std::filesystem::path& dir, int f, mrt::tools::Truth& truth,
                mrt::tools::GrayImage& img) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", f);
  const auto json = dir / (std::string(name) + ".json");
  if (!std::filesystem::exists(json)) return false;
  std::string err;
  INFO(json);
  REQUIRE(mrt::tools::read_truth(json.string(), truth, err));
  REQUIRE(mrt::tools::read_pgm((dir / (std::string(name) + ".pgm")).string(), img, err));
  REQUIRE(img.width == truth.width);
  REQUIRE(img.height == truth.height);
  return true;
}

double agreement(const Tally& t, PartClass c) { return double(t.agree[c]) / std::max(1L, t.probes[c]); }

}  // namespace

TEST_CASE("agreement with the independent renderer of shared/testdata", "[render][agreement]") {
  const auto root = mrt_test::testdata_dir();
  long frames = 0;
  for (const char* set : {"small16", "arena64", "rggb-r17"}) {
    Tally t;
    mrt::tools::Truth truth;
    mrt::tools::GrayImage theirs;
    for (int f = 0; load_frame(root / set, f, truth, theirs); ++f) {
      ++frames;
      SceneSpec scene = scene_from_truth(truth);  // default noise, blur, floor
      scene.seed = 1000 + f;
      tally_frame(truth, theirs, render_scene(scene), t);
    }
    for (int c = 0; c < NClasses; ++c) {
      INFO(set << " " << kClassNames[c]);
      REQUIRE(t.probes[c] > 0);
      double ours = double(t.ours_ok[c]) / t.probes[c];
      double theirs_ok = double(t.theirs_ok[c]) / t.probes[c];
      WARN(set << " " << kClassNames[c] << ": " << t.probes[c] << " probes, agree "
               << 100 * agreement(t, static_cast<PartClass>(c)) << " %, ours as expected " << 100 * ours
               << " %, theirs as expected " << 100 * theirs_ok << " %");
      CHECK(agreement(t, static_cast<PartClass>(c)) >= 0.99);
      CHECK(ours >= 0.995);
    }
  }
  CHECK(frames == 9);
}

// The comparison has teeth: each classic convention mistake, made on purpose,
// drops the agreement well below the 99 % demanded above.
TEST_CASE("agreement check catches convention mistakes", "[render][agreement]") {
  const auto dir = mrt_test::testdata_dir() / "small16";
  mrt::tools::Truth truth;
  mrt::tools::GrayImage theirs;
  REQUIRE(load_frame(dir, 0, truth, theirs));
  auto run = [&](auto mutate) {
    SceneSpec scene = scene_from_truth(truth);
    mutate(scene);
    Tally t;
    tally_frame(truth, theirs, render_scene(scene), t);
    return t;
  };
  // y-up heading (heading negated): pentagon and barcode land mirrored.
  Tally y_up = run([](SceneSpec& s) { for (auto& r : s.robots) r.heading = -r.heading; });
  WARN("heading negated: black " << 100 * agreement(y_up, BlackC) << " %, white " << 100 * agreement(y_up, WhiteC) << " %");
  CHECK(agreement(y_up, BlackC) < 0.9);
  // Barcode rows swapped (row 0 taken as the robot's right).
  Tally rows = run([](SceneSpec& s) {
    for (auto& r : s.robots) r.id = ((r.id & 7) << 3) | (r.id >> 3);
  });
  WARN("barcode rows swapped: bit-1 cells " << 100 * agreement(rows, Bit1C) << " % of " << rows.probes[Bit1C]);
  CHECK(agreement(rows, Bit1C) < 0.9);
  // Barcode columns counted from the far end instead of from the pentagon.
  Tally cols = run([](SceneSpec& s) {
    for (auto& r : s.robots) {
      int id = 0;
      for (int b = 0; b < 6; ++b)
        if ((r.id >> b) & 1) id |= 1 << (3 * (b / 3) + 2 - b % 3);
      r.id = id;
    }
  });
  WARN("barcode columns reversed: bit-1 cells " << 100 * agreement(cols, Bit1C) << " % of " << cols.probes[Bit1C] << ", bit-0 cells " << 100 * agreement(cols, Bit0C) << " %");
  CHECK(agreement(cols, Bit1C) < 0.9);
  // Bayer phase off by one row (GRBG read as BGGR): R and B sites trade.
  Tally phase = run([](SceneSpec& s) { s.bayer = MRT_BAYER_BGGR; });
  WARN("Bayer phase shifted: ring " << 100 * agreement(phase, RingC) << " %");
  CHECK(agreement(phase, RingC) < 0.9);
}
