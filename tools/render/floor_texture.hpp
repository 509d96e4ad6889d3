// The arena floor: grey with smooth blotches, like a worn textured surface.
#pragma once

#include <cstdint>
#include <vector>

namespace mrt::render {

// Fills `out` (width * height values) with level + amplitude * t(x, y), where
// t in [-1, 1] is two octaves of smoothed value noise (cells of 48 and 11 px:
// larger than the ring's edges so it never looks like one).
void fill_floor(std::vector<float>& out, int width, int height, double level, double amplitude,
                uint64_t seed);

}  // namespace mrt::render
