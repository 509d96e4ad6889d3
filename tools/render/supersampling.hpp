// How finely the renderers sample a pixel where they anti-alias edges.
#pragma once

namespace mrt::render {

// Samples per pixel side (4 x 4 per pixel) for marker rings and cells, rig
// views and chessboard squares alike: edge levels in 1/16 steps, finer than
// the sensor noise the frames carry.
inline constexpr int kSamplesPerPixelSide = 4;
inline constexpr float kSampleWeight = 1.0f / (kSamplesPerPixelSide * kSamplesPerPixelSide);

// Where sample i (0..kSamplesPerPixelSide-1) lies along a pixel side, from
// its centre: the samples sit at the centres of equal sub-pixels.
inline double sample_offset(int i) { return (i + 0.5) / kSamplesPerPixelSide - 0.5; }

}  // namespace mrt::render
