// The faults of a rendered sequence as the library's decoder sees them
// (mrt_track_frame on every frame of a seq16-like sequence): a misprinted
// marker reads as another ID or as unknown, every other shown marker as its
// own, and a hidden one is not found at all.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "marker_renderer.hpp"
#include "mrt/mrt.h"
#include "sequence_scene.hpp"

using namespace mrt::render;

namespace {

using Context = std::unique_ptr<mrt_context, void (*)(mrt_context*)>;
using Tracker = std::unique_ptr<mrt_tracker, void (*)(mrt_tracker*)>;

// The pose within 0.5 R of (x, y) (score.py's match), or nullptr.
const mrt_pose* pose_near(const std::vector<mrt_pose>& poses, double x, double y, double r) {
  const mrt_pose* best = nullptr;
  double best_d = 0.5 * r;
  for (const mrt_pose& p : poses) {
    const double d = std::hypot(p.x - x, p.y - y);
    if (d <= best_d) best = &p, best_d = d;
  }
  return best;
}

}  // namespace

TEST_CASE("rendered sequence: misprints decode to another ID or unknown, the rest right, hidden unseen",
          "[render][sequence][decode]") {
  SequenceSpec spec;  // seq16's: 30 fps, up to 340 px/s
  spec.frames = 30;
  spec.exposure_ms = 2;
  spec.misprint_fraction = 0.05;  // 18 of 360
  spec.hide_fraction = 0.03;      // 11 of 360
  spec.seed = 11;
  LayoutSpec layout;
  layout.width = layout.height = 768;
  layout.robots = 12;
  layout.distractors = 0;  // as mrt-render --sequence: robots would drive over them
  const Sequence seq = make_sequence(spec, layout, SceneSpec{}, MRT_BAYER_GRBG);

  mrt_context* raw_ctx = nullptr;
  const char* device = std::getenv("MRT_TEST_DEVICE");
  INFO(mrt_last_error());
  REQUIRE(mrt_context_create(device ? device : "pocl", &raw_ctx) == MRT_SUCCESS);
  Context ctx(raw_ctx, mrt_context_destroy);
  mrt_params p;
  mrt_params_default(&p);
  p.width = p.height = 768;
  p.radius_px = 13;
  mrt_tracker* raw_tracker = nullptr;
  REQUIRE(mrt_tracker_create(ctx.get(), &p, &raw_tracker) == MRT_SUCCESS);
  Tracker tracker(raw_tracker, mrt_tracker_destroy);

  long misprints = 0, misprints_other = 0, misprints_unknown = 0, shown = 0, shown_right = 0, hidden = 0;
  for (long f = 0; f < spec.frames; ++f) {
    const RenderedFrame frame = render_scene(sequence_frame_scene(seq, f));
    const mrt::tools::Truth truth = sequence_frame_truth(seq, f);
    std::vector<mrt_pose> poses(256);
    size_t n = 0;
    INFO(mrt_last_error());
    REQUIRE(mrt_track_frame(tracker.get(), frame.mosaic.data(), frame.mosaic.size(), poses.data(), poses.size(),
                            &n, nullptr) == MRT_SUCCESS);
    poses.resize(n);
    for (size_t i = 0; i < truth.robots.size(); ++i) {
      const auto& r = truth.robots[i];
      const mrt_pose* found = pose_near(poses, r.x, r.y, truth.radius_px);
      INFO("frame " << f << " robot " << r.id << " read " << (found ? found->id : -2));
      if (!*r.visible) {
        ++hidden;
        CHECK(found == nullptr);
        continue;
      }
      REQUIRE(found != nullptr);
      if (seq.faults.printed_id[f][i] >= 0) {
        ++misprints;
        CHECK(found->id != r.id);
        misprints_other += found->id >= 0 && found->id != r.id;
        misprints_unknown += found->id < 0;
      } else {
        ++shown;
        shown_right += found->id == r.id;
        CHECK(found->id == r.id);
      }
    }
  }
  INFO("misprints " << misprints << " (" << misprints_other << " another ID, " << misprints_unknown
                    << " unknown), shown " << shown << " (" << shown_right << " right), hidden " << hidden);
  CHECK(misprints == seq.faults.misprinted_slots);
  CHECK(hidden == seq.faults.hidden_slots);
  CHECK(misprints >= 15);
  CHECK(hidden >= 10);
}
