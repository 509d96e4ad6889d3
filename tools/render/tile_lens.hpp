// The frame's 2 x 2 camera tiles and the barrel distortion of each lens
// about its own tile's centre (the "Real optics" issue's model).
#pragma once

namespace mrt::render {

// Camera k's pixels: x0 <= x < x1, y0 <= y < y1. Camera 0 is top-left, 1
// top-right, 2 bottom-left, 3 bottom-right, split at width / 2 and
// height / 2 as camera_gain is.
struct CameraTile {
  int x0, y0, x1, y1;
};
CameraTile camera_tile(int width, int height, int camera);

// The camera whose tile holds image point (x, y) (pixel centres at integers).
int camera_at(int width, int height, double x, double y);

// Radial barrel distortion about the tile's centre c, with h half the
// tile's width: an undistorted point at offset u = p_u - c, rho = |u| / h,
// is imaged at p_d = c + u (1 - d rho^2), so d = 0.04 shows the midpoint of
// the tile's edge 4 % closer to the centre. The polynomial holds out to the
// tile's corner (rho = sqrt 2), all the tile is responsible for; beyond, on
// what only the neighbouring tiles should show, it goes on along its tangent.
// Past its maximum at rho = 1 / sqrt(3 d) the polynomial folds back (for
// d > 0.074 it no longer reaches the tile's corners), which the tangent
// avoids: every pixel then has one pre-image. For 0 <= d < 1/6 the map
// shrinks every distance (both local scales are in (0, 1]), so an object
// of extent e about p_u lies within e of its image about p_d.
class TileLens {
 public:
  TileLens(const CameraTile& tile, double d);

  bool is_identity() const { return d_ == 0; }
  // Exact copies of the input when d == 0.
  void distort(double xu, double yu, double& xd, double& yd) const;
  void undistort(double xd, double yd, double& xu, double& yu) const;
  // d p_d / d p_u at an undistorted point, row-major {dxd/dxu, dxd/dyu, dyd/dxu, dyd/dyu}.
  void jacobian(double xu, double yu, double j[4]) const;
  // The smaller local scale anywhere within `extent` px of undistorted point
  // (xu, yu): an image pixel there spans at most 1 / min_scale scene pixels.
  double min_scale(double xu, double yu, double extent) const;

 private:
  double radial(double rho) const;  // rho_d of rho_u
  double slope(double rho) const;   // d rho_d / d rho_u

  double cx_, cy_, h_, d_;
  double knee_, knee_d_, knee_slope_;  // rho_u, rho_d and slope where the tangent takes over
};

}  // namespace mrt::render
