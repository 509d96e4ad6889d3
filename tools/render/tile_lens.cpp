#include "tile_lens.hpp"

#include <cmath>

namespace mrt::render {

CameraTile camera_tile(int width, int height, int camera) {
  const int sx = width / 2, sy = height / 2;
  const bool right = camera & 1, bottom = camera & 2;
  return {right ? sx : 0, bottom ? sy : 0, right ? width : sx, bottom ? height : sy};
}

int camera_at(int width, int height, double x, double y) {
  // Pixel width / 2 is the first of the right tiles; their border runs
  // half a pixel before its centre.
  return (y < height / 2 - 0.5 ? 0 : 2) + (x < width / 2 - 0.5 ? 0 : 1);
}

TileLens::TileLens(const CameraTile& t, double d)
    : cx_(0.5 * (t.x0 + t.x1 - 1)), cy_(0.5 * (t.y0 + t.y1 - 1)), h_(0.5 * (t.x1 - t.x0)), d_(d) {
  knee_ = std::sqrt(2.0);
  knee_d_ = knee_ * (1 - 2 * d);
  knee_slope_ = 1 - 6 * d;
}

double TileLens::radial(double rho) const {
  return rho <= knee_ ? rho * (1 - d_ * rho * rho) : knee_d_ + knee_slope_ * (rho - knee_);
}

double TileLens::slope(double rho) const { return rho <= knee_ ? 1 - 3 * d_ * rho * rho : knee_slope_; }

void TileLens::distort(double xu, double yu, double& xd, double& yd) const {
  const double ux = xu - cx_, uy = yu - cy_, rho = std::hypot(ux, uy) / h_;
  if (d_ == 0 || rho == 0) {
    xd = xu;
    yd = yu;
    return;
  }
  const double f = radial(rho) / rho;
  xd = cx_ + ux * f;
  yd = cy_ + uy * f;
}

void TileLens::undistort(double xd, double yd, double& xu, double& yu) const {
  const double ux = xd - cx_, uy = yd - cy_, rho_d = std::hypot(ux, uy) / h_;
  if (d_ == 0 || rho_d == 0) {
    xu = xd;
    yu = yd;
    return;
  }
  double rho;
  if (rho_d >= knee_d_) {
    rho = knee_ + (rho_d - knee_d_) / knee_slope_;
  } else {
    // Newton on rho (1 - d rho^2) = rho_d. The polynomial is concave and
    // rises, so from rho = rho_d (below the root) every step stays below it
    // and the steps shrink quadratically.
    rho = rho_d;
    for (int i = 0; i < 30; ++i) {
      const double step = (rho_d - radial(rho)) / slope(rho);
      rho += step;
      if (step < 1e-13) break;
    }
  }
  const double f = rho / rho_d;
  xu = cx_ + ux * f;
  yu = cy_ + uy * f;
}

void TileLens::jacobian(double xu, double yu, double j[4]) const {
  const double ux = xu - cx_, uy = yu - cy_, r = std::hypot(ux, uy), rho = r / h_;
  if (d_ == 0 || rho == 0) {
    j[0] = j[3] = 1;
    j[1] = j[2] = 0;
    return;
  }
  // Tangential scale m = rho_d / rho, radial scale s: J = m I + (s - m) n n^T.
  const double m = radial(rho) / rho, s = slope(rho), nx = ux / r, ny = uy / r;
  j[0] = m + (s - m) * nx * nx;
  j[1] = j[2] = (s - m) * nx * ny;
  j[3] = m + (s - m) * ny * ny;
}

double TileLens::min_scale(double xu, double yu, double extent) const {
  if (d_ == 0) return 1;
  // The radial scale falls with rho and never exceeds the tangential one.
  return slope((std::hypot(xu - cx_, yu - cy_) + extent) / h_);
}

}  // namespace mrt::render
