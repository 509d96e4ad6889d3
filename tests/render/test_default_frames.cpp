// Frames made without any optics option are pinned byte for byte: the
// hashes below were computed before the optics of the "Real optics" issue
// existed, so every new imperfection must stay off by default. A change of
// compiler or OpenCV that moves a float rounding can change them too; then
// recompute them at a commit before the change that is being checked.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "marker_renderer.hpp"
#include "scene_truth.hpp"

using namespace mrt::render;

namespace {

// FNV-1a, 64 bit: a short, fixed checksum of bytes.
uint64_t fnv1a(const uint8_t* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

uint64_t frame_hash(const SceneSpec& s) {
  const RenderedFrame f = render_scene(s);
  return fnv1a(f.mosaic.data(), f.mosaic.size());
}

uint64_t truth_hash(const SceneSpec& s) {
  const std::string text = mrt::tools::format_truth(truth_from_scene(s));
  return fnv1a(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

}  // namespace

TEST_CASE("default frames and truth are byte-identical to the renderer before optics",
          "[render][default]") {
  // Default layout and imaging: robots on the seams, touching pairs, distractors.
  LayoutSpec L;
  L.width = L.height = 256;
  L.robots = 12;
  L.seed = 21;
  const SceneSpec plain = random_scene(L);
  CHECK(frame_hash(plain) == 0x61b57354e776c71aull);
  CHECK(truth_hash(plain) == 0xe11e81304fbde5bbull);
  // The older knobs: pattern, blue rings, per-camera gain, blur, noise, light.
  L.width = 320;
  L.height = 192;
  L.blue_fraction = 0.5;
  L.seed = 22;
  SceneSpec knobs = random_scene(L);
  knobs.bayer = MRT_BAYER_RGGB;
  knobs.camera_gain[1] = 1.3;
  knobs.camera_gain[2] = 0.7;
  knobs.blur_sigma = 1.4;
  knobs.noise_sigma = 6;
  knobs.light_gradient = 0.3;
  CHECK(frame_hash(knobs) == 0xcd7cc47bf3346652ull);
  CHECK(truth_hash(knobs) == 0x45a38c4cd454f709ull);
}
