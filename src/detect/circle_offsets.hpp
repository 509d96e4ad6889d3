// The sample points of the detection circle, shared by CSW and CHT: point k
// is (round(r cos(2 pi k / n)), round(r sin(2 pi k / n))). CSW counts edge
// pixels at centre + offset; CHT lets each edge pixel vote at pixel - offset,
// so with the same table both give the same score map.
#pragma once

#include <CL/cl.h>

#include <vector>

namespace mrt::detect {

// n points (16 or 32, or any n >= 4) on a circle of radius r (> 0) in
// detection-grid pixels. Duplicated integer points (small r) are kept: each
// angle votes once, as in the reference design.
std::vector<cl_short2> circle_offsets(float radius, int n);

// Largest |dx| or |dy| of the table (the halo a tile needs).
int max_offset(const std::vector<cl_short2> &offsets);

}  // namespace mrt::detect
