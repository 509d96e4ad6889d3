// The fitted frame a marker is read in: its ring's centre, size and shape.
// A ring seen through a distorting lens or a tilted camera is an ellipse;
// `to_marker` maps image offsets from the centre to a frame where it is the
// circle of radius `radius`, so the pentagon and the barcode are read as
// printed. Headings found there map back to the image with `to_image`.
#ifndef MRT_DECODE_MARKER_FRAME_HPP
#define MRT_DECODE_MARKER_FRAME_HPP

#include <algorithm>
#include <cmath>

namespace mrt {
namespace decode {

struct MarkerFrame {
  double cx = 0, cy = 0;  // ring centre, crop px
  double radius = 0;      // R of the normalised frame, px: the ring's area-equivalent outer radius
  double axis_ratio = 1;  // short / long axis of the ring
  double axis_angle = 0;  // direction of the long axis, radians
  // Symmetric maps image offset -> frame offset and back.
  double m00 = 1, m01 = 0, m11 = 1;
  double i00 = 1, i01 = 0, i11 = 1;

  // An ellipse r(t) = r0 (1 + e_c cos 2t + e_s sin 2t) (first order in e).
  static MarkerFrame from_ellipse(double cx, double cy, double outer_radius, double e_c, double e_s) {
    MarkerFrame f;
    f.cx = cx;
    f.cy = cy;
    const double e = std::min(std::hypot(e_c, e_s), 0.5);
    const double along = outer_radius * (1 + e), across = outer_radius * (1 - e);
    f.radius = std::sqrt(along * across);
    f.axis_ratio = across / along;
    f.axis_angle = 0.5 * std::atan2(e_s, e_c);
    const double c = std::cos(f.axis_angle), s = std::sin(f.axis_angle);
    // M = Rot(a) diag(R / along, R / across) Rot(-a), and its inverse.
    const double ka = f.radius / along, kc = f.radius / across;
    f.m00 = ka * c * c + kc * s * s;
    f.m01 = (ka - kc) * c * s;
    f.m11 = ka * s * s + kc * c * c;
    f.i00 = c * c / ka + s * s / kc;
    f.i01 = (1 / ka - 1 / kc) * c * s;
    f.i11 = s * s / ka + c * c / kc;
    return f;
  }

  void to_marker(double dx, double dy, double& u, double& v) const {
    u = m00 * dx + m01 * dy;
    v = m01 * dx + m11 * dy;
  }
  // Image direction of a heading found in the normalised frame.
  double heading_to_image(double heading) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return std::atan2(i01 * c + i11 * s, i00 * c + i01 * s);
  }
  // Normalised-frame heading of an image direction.
  double heading_to_marker(double heading) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return std::atan2(m01 * c + m11 * s, m00 * c + m01 * s);
  }
};

}  // namespace decode
}  // namespace mrt

#endif
