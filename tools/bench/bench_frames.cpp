#include "bench_frames.hpp"

#include <chrono>
#include <stdexcept>

#include "marker_renderer.hpp"
#include "scene_layout.hpp"
#include "scene_truth.hpp"

namespace mrt::bench {

FrameSet render_frame_set(const SetSpec& spec, int count, unsigned long long seed) {
  const auto t0 = std::chrono::steady_clock::now();
  FrameSet set;
  set.spec = spec;
  for (int i = 0; i < count; ++i) {
    mrt::render::LayoutSpec l;
    l.width = l.height = spec.size;
    l.robots = spec.robots;
    l.blue_fraction = spec.two_colors ? 0.5 : 0.0;
    // Distinct per set and frame, so no two sets time the very same scene.
    l.seed = seed * 1000003ull + static_cast<unsigned long long>(spec.size) * 7919ull +
             static_cast<unsigned long long>(spec.robots) * 131ull + (spec.two_colors ? 17ull : 0ull) +
             static_cast<unsigned long long>(i);
    mrt::render::SceneSpec scene;
    // The renderer puts robots/8 of them on the camera seams, a third of those
    // near the four-camera corner, which has no room for that many beyond ~100
    // robots: other seeds first, then a layout without forced seam robots.
    for (int attempt = 0;; ++attempt) {
      try {
        scene = mrt::render::random_scene(l);
        break;
      } catch (const std::runtime_error&) {
        if (attempt == 4 && l.across_seams) {
          l.across_seams = false;
        } else if (attempt >= 8) {
          throw;
        }
        l.seed += 7777;
      }
    }
    if (!l.across_seams) set.forced_seams = false;
    mrt::render::RenderedFrame rf = mrt::render::render_scene(scene);
    BenchFrame f;
    f.mosaic = std::move(rf.mosaic);
    f.truth = mrt::render::truth_from_scene(scene);
    // Set from the scene's 6-bit barcode value, so the tracker's convention
    // (id + 64 for blue rings) holds whatever truth_from_scene does with it.
    for (size_t k = 0; k < f.truth.robots.size(); ++k)
      f.truth.robots[k].id = scene.robots[k].id + (scene.robots[k].color == MRT_COLOR_BLUE ? 64 : 0);
    set.width = rf.width;
    set.height = rf.height;
    set.bayer = scene.bayer;
    set.radius_px = scene.radius_px;
    set.frames.push_back(std::move(f));
  }
  set.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return set;
}

mrt_params params_for(const FrameSet& set) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = set.width;
  p.height = set.height;
  p.bayer = set.bayer;
  p.radius_px = static_cast<float>(set.radius_px);
  p.num_colors = set.spec.two_colors ? 2 : 1;
  // Room for every robot of the largest sets without truncation.
  if (p.max_robots < 2 * set.spec.robots) p.max_robots = 2 * set.spec.robots;
  // A set with more robots than IDs (64 per colour) wears each ID several
  // times, as the renderer lays it out: unique_ids would take every
  // repeated ID for a misread and report it unknown (ID 0 % at 2048x256).
  if (set.spec.robots > 64 * p.num_colors) p.unique_ids = 0;
  return p;
}

}  // namespace mrt::bench
