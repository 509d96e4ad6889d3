// Ray sampling of the ringness image: rays from an origin inside the white
// disc cross the marker's ring, and each ray's first strong run of ringness
// gives one inner (rising) and one outer (falling) edge point of the ring at
// half that run's own peak. The origin lies inside the disc, so a
// neighbour's ring or a distractor can only come after ours along a ray.
#ifndef MRT_DECODE_RING_RAYS_HPP
#define MRT_DECODE_RING_RAYS_HPP

#include <vector>

#include "decode/image.hpp"

namespace mrt {
namespace decode {

constexpr int kRingRays = 64;

// Which rays to cast and where along them to sample.
struct RaySpan {
  double origin_x = 0, origin_y = 0;  // crop px
  double r_first = 0, r_last = 0;     // sampled radii, px from the origin
  double step = 0.5;                  // px between samples
  int ray_step = 1;                   // every ray_step-th of the kRingRays directions
  double max_run_width = 0;           // a run wider than this (px) keeps only its inner edge
};

enum class EdgeKind : unsigned char { Inner = 0, Outer = 1 };

struct RingEdgePoint {
  double x = 0, y = 0;  // crop px
  EdgeKind kind = EdgeKind::Inner;
  int ray = 0;          // 0..kRingRays-1
  bool inlier = true;   // kept by the robust fit
};

// One ray's crossing of the ring.
struct RayCrossing {
  double r_inner = 0, r_outer = 0;  // half-peak crossings, px from the origin (outer 0: none)
  double peak = 0;                  // the run's peak ringness
  bool found = false;
};

struct RayScan {
  double origin_x = 0, origin_y = 0;
  double level = 0;   // typical ring ringness: median of the rays' maxima
  int visible = 0;    // rays that stay in the crop up to the ring
  int rays = 0;       // rays cast
  std::vector<RingEdgePoint> points;
  RayCrossing crossing[kRingRays];
  bool complete[kRingRays] = {};  // the ray stayed in the crop over all its samples
};

// Casts the rays of `span` over `ringness` (ringness_from_mosaic's
// neighbourhoods, kQuad8), sampling only inside `valid` (rays stop where
// they leave it, so mirrored border pixels never count).
void cast_rays(const Image& ringness, const Rect& valid, const RaySpan& span, RayScan& out);

// Unit directions of the rays, 2 pi k / kRingRays: one table, read inline
// by every unit that walks the rays (a call per ray and axis cost more
// than the load).
struct RayDirections {
  double dx[kRingRays], dy[kRingRays];
};
extern const RayDirections kRayDirections;

// Unit direction of ray k.
inline double ray_dx(int k) { return kRayDirections.dx[k]; }
inline double ray_dy(int k) { return kRayDirections.dy[k]; }

}  // namespace decode
}  // namespace mrt

#endif
