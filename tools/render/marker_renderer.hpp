// Synthetic raw Bayer frames of marked robots: our own implementation of
// shared/MARKER.md, independent of the renderer that made shared/testdata.
#pragma once

#include "marker_model.hpp"
#include "scene_layout.hpp"
#include "scene_spec.hpp"

namespace mrt::render {

// Floor, distractors, anti-aliased markers (at their camera's radius scale
// and tilt, averaged over their motion) and cables in sRGB, each pixel seen
// through its camera tile's lens; then optics blur, glints, lighting,
// per-camera gain, exposure and white balance; then the Bayer mosaic, sensor
// noise and rounding to 8 bits. Supersampled only near edges: a 2048 x 2048
// frame of 64 robots takes a fraction of a second, a few times that with
// every optics imperfection on. Deterministic for a given spec (seed
// included). Throws std::invalid_argument for a bad spec.
RenderedFrame render_scene(const SceneSpec& scene);

// Which colour channel (0 R, 1 G, 2 B) the sensor samples at (x, y).
int bayer_channel(mrt_bayer bayer, int x, int y);

}  // namespace mrt::render
