// Synthetic raw Bayer frames of marked robots: our own implementation of
// shared/MARKER.md, independent of the renderer that made shared/testdata.
#pragma once

#include "marker_model.hpp"
#include "scene_layout.hpp"
#include "scene_spec.hpp"

namespace mrt::render {

// Floor, distractors and anti-aliased markers in sRGB, then optics blur,
// lighting and per-camera gain, then the Bayer mosaic, sensor noise and
// rounding to 8 bits. Deterministic for a given spec (seed included).
// Throws std::invalid_argument for a bad spec.
RenderedFrame render_scene(const SceneSpec& scene);

// Which colour channel (0 R, 1 G, 2 B) the sensor samples at (x, y).
int bayer_channel(mrt_bayer bayer, int x, int y);

}  // namespace mrt::render
