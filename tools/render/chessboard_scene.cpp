#include "chessboard_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

#include "common/camera_geometry.hpp"
#include "rng.hpp"
#include "supersampling.hpp"

namespace mrt::render {
namespace {

constexpr float kBlack = 25, kWhite = 235, kBackground = 90;
constexpr double kMinTiltDeg = 10, kMaxTiltDeg = 40, kMaxRollDeg = 30;
constexpr double kMinSpan = 0.4, kMaxSpan = 0.7;  // board width over image width
constexpr int kEdgeMarginPx = 6;                  // board border kept this far inside the image

void check(const ChessboardSpec& b) {
  if (b.cols < 2 || b.rows < 2 || b.cols > 64 || b.rows > 64)
    throw std::invalid_argument("chessboard: inner corners must be 2..64 each way");
  if (!(b.square_mm > 0 && b.square_mm <= 1000)) throw std::invalid_argument("chessboard: square must be 0..1000 mm");
}

// The board's outline with its border, densely (distortion bends edges).
std::vector<cv::Point3d> board_outline(const ChessboardSpec& b) {
  const double s = b.square_mm, x0 = -2 * s, y0 = -2 * s, x1 = (b.cols + 1) * s, y1 = (b.rows + 1) * s;
  std::vector<cv::Point3d> pts;
  for (int k = 0; k <= 16; ++k) {
    const double t = k / 16.0;
    pts.emplace_back(x0 + t * (x1 - x0), y0, 0);
    pts.emplace_back(x0 + t * (x1 - x0), y1, 0);
    pts.emplace_back(x0, y0 + t * (y1 - y0), 0);
    pts.emplace_back(x1, y0 + t * (y1 - y0), 0);
  }
  return pts;
}

// Board colour at board point (x, y) mm: squares of the (cols+1) x (rows+1)
// pattern from (-s, -s), square (0, 0) black, a white border around it.
float board_level(const ChessboardSpec& b, double x, double y) {
  const double s = b.square_mm;
  const double a = std::floor(x / s) + 1, c = std::floor(y / s) + 1;
  if (a < -1 || c < -1 || a > b.cols + 1 || c > b.rows + 1) return kBackground;
  if (a < 0 || c < 0 || a > b.cols || c > b.rows) return kWhite;
  return (static_cast<long>(a + c) & 1) ? kWhite : kBlack;
}

// Distance (mm) from board point (x, y) to the nearest edge where the
// colour changes: the board's outline and, on the checkered part, the
// square edges; `margin` and more where none is that near (off the board).
double edge_distance(const ChessboardSpec& b, double x, double y, double margin) {
  const double s = b.square_mm;
  const double x0 = -2 * s, x1 = (b.cols + 1) * s, y0 = -2 * s, y1 = (b.rows + 1) * s;
  if (x < x0 - margin || x > x1 + margin || y < y0 - margin || y > y1 + margin) return margin;
  double d = std::min({std::fabs(x - x0), std::fabs(x - x1), std::fabs(y - y0), std::fabs(y - y1)});
  if (x > -s - margin && x < b.cols * s + margin && y > -s - margin && y < b.rows * s + margin) {
    const double fx = x / s - std::floor(x / s), fy = y / s - std::floor(y / s);
    d = std::min(d, s * std::min({fx, 1 - fx, fy, 1 - fy}));
  }
  return d;
}

}  // namespace

std::vector<BoardPose> chessboard_poses(const mrt::tools::CameraCalibration& cam, const ChessboardSpec& b,
                                        int count, uint64_t seed) {
  check(b);
  if (count < 1 || count > 1000) throw std::invalid_argument("chessboard: poses must be 1..1000");
  Rng rng = Rng::stream(seed, 0xC4E55ull);
  const double f = cam.camera_matrix[0], s = b.square_mm;
  const double board_w = (b.cols + 3) * s;
  const std::vector<cv::Point3d> outline = board_outline(b);
  const cv::Point3d centre((b.cols - 1) * s / 2, (b.rows - 1) * s / 2, 0);
  std::vector<BoardPose> poses;
  for (int n = 0; n < count; ++n) {
    bool found = false;
    for (int attempt = 0; attempt < 2000 && !found; ++attempt) {
      const double span = rng.uniform(kMinSpan, kMaxSpan);
      const double depth = f * board_w / (span * cam.image_width);
      const double tilt = rng.uniform(kMinTiltDeg, kMaxTiltDeg) * M_PI / 180, lean = rng.uniform(-M_PI, M_PI);
      const double roll = rng.uniform(-kMaxRollDeg, kMaxRollDeg) * M_PI / 180;
      cv::Matx33d r_tilt, r_roll;
      cv::Rodrigues(cv::Vec3d(std::cos(lean), std::sin(lean), 0) * tilt, r_tilt);
      cv::Rodrigues(cv::Vec3d(0, 0, roll), r_roll);
      const cv::Matx33d r = r_tilt * r_roll;
      // The board's centre over one of 3 x 3 image regions in turn.
      const int region = n % 9;
      const double px = (region % 3 + rng.uniform(0.1, 0.9)) / 3 * cam.image_width;
      const double py = (region / 3 + rng.uniform(0.1, 0.9)) / 3 * cam.image_height;
      const cv::Point2d ray = mrt::tools::undistort_to_normalised(cam, {{px, py}})[0];
      const cv::Vec3d t = cv::Vec3d(ray.x, ray.y, 1) * depth - r * cv::Vec3d(centre.x, centre.y, centre.z);
      BoardPose pose;
      cv::Rodrigues(r, pose.rvec);
      pose.tvec = t;
      bool inside = true;
      for (const cv::Point3d& p : outline) {
        const cv::Vec3d c = r * cv::Vec3d(p.x, p.y, p.z) + t;
        inside = inside && c[2] > 0;
      }
      if (!inside) continue;
      std::vector<cv::Point2d> img;
      cv::projectPoints(outline, pose.rvec, pose.tvec, mrt::tools::camera_matrix_of(cam),
                        mrt::tools::distortion_of(cam), img);
      for (const cv::Point2d& p : img)
        inside = inside && p.x >= kEdgeMarginPx && p.y >= kEdgeMarginPx &&
                 p.x <= cam.image_width - 1 - kEdgeMarginPx && p.y <= cam.image_height - 1 - kEdgeMarginPx;
      if (!inside) continue;
      poses.push_back(pose);
      found = true;
    }
    if (!found) throw std::invalid_argument("chessboard: the board does not fit in the image at any pose tried");
  }
  return poses;
}

RenderedFrame render_chessboard(const mrt::tools::CameraCalibration& cam, const PixelRays& rays,
                                const ChessboardSpec& b, const BoardPose& pose, const SensorSpec& sensor) {
  check(b);
  cv::Matx33d r;
  cv::Rodrigues(pose.rvec, r);
  const cv::Vec3d normal(r(0, 2), r(1, 2), r(2, 2));
  const double plane = normal.dot(pose.tvec);
  const cv::Matx33d to_board = r.t();
  // Board point under the camera ray (x, y, 1); false when it misses the board plane.
  auto board_point = [&](const cv::Point2d& ray, double& bx, double& by) {
    const cv::Vec3d d(ray.x, ray.y, 1);
    const double denom = normal.dot(d);
    if (std::fabs(denom) < 1e-12) return false;
    const double lambda = plane / denom;
    if (!(lambda > 0)) return false;
    const cv::Vec3d p = to_board * (d * lambda - pose.tvec);
    bx = p[0];
    by = p[1];
    return true;
  };
  // Only pixels within the box of the board's image can show it (the dense
  // outline follows the lens's bend of its edges; 2 px more for the samples).
  std::vector<cv::Point2d> outline;
  cv::projectPoints(board_outline(b), pose.rvec, pose.tvec, mrt::tools::camera_matrix_of(cam),
                    mrt::tools::distortion_of(cam), outline);
  double bx0 = 1e18, bx1 = -1e18, by0 = 1e18, by1 = -1e18;
  for (const cv::Point2d& p : outline) {
    bx0 = std::min(bx0, p.x), bx1 = std::max(bx1, p.x), by0 = std::min(by0, p.y), by1 = std::max(by1, p.y);
  }
  // A board reaching behind the camera projects nowhere useful: trace every pixel.
  for (const cv::Point3d& p : board_outline(b))
    if ((r * cv::Vec3d(p.x, p.y, p.z) + pose.tvec)[2] <= 0) {
      bx0 = by0 = -1e18;
      bx1 = by1 = 1e18;
    }
  cv::Mat_<cv::Vec3f> img(cam.image_height, cam.image_width, cv::Vec3f(kBackground, kBackground, kBackground));
  const int y_lo = static_cast<int>(std::clamp(std::floor(by0) - 2, 0.0, img.rows - 1.0));
  const int y_hi = static_cast<int>(std::clamp(std::ceil(by1) + 2, 0.0, img.rows - 1.0));
  const int x_lo = static_cast<int>(std::clamp(std::floor(bx0) - 2, 0.0, img.cols - 1.0));
  const int x_hi = static_cast<int>(std::clamp(std::ceil(bx1) + 2, 0.0, img.cols - 1.0));
  for (int y = y_lo; y <= y_hi; ++y)
    for (int x = x_lo; x <= x_hi; ++x) {
      double bx, by, nx, ny;
      if (!board_point(rays.at(x, y), bx, by) || !board_point(rays.at(x + 1, y), nx, ny)) {
        img(y, x) = {kBackground, kBackground, kBackground};
        continue;
      }
      const double margin = 1.5 * std::hypot(nx - bx, ny - by);  // beyond half a pixel diagonal
      float level;
      if (edge_distance(b, bx, by, margin) >= margin) {
        level = board_level(b, bx, by);
      } else {
        float acc = 0;
        for (int j = 0; j < kSamplesPerPixelSide; ++j)
          for (int i = 0; i < kSamplesPerPixelSide; ++i) {
            double sx, sy;
            acc += board_point(rays.at(x + sample_offset(i), y + sample_offset(j)), sx, sy)
                       ? board_level(b, sx, sy)
                       : kBackground;
          }
        level = acc * kSampleWeight;
      }
      img(y, x) = {level, level, level};
    }
  return sensor_mosaic(img, sensor);
}

}  // namespace mrt::render
