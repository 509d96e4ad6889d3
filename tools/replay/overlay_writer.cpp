#include "overlay_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "camera_geometry.hpp"
#include "frame_source.hpp"

namespace fs = std::filesystem;

namespace mrt::replay {
namespace {

// The ring itself is red: outlines in green and yellow stand out against it
// and against the white disc; magenta marks poses not to trust.
const cv::Scalar kRingColor(60, 220, 60);
const cv::Scalar kArrowColor(0, 230, 255);
const cv::Scalar kLowColor(255, 0, 255);
// --explain: rejected clusters in cyan, a colour no robot is drawn in.
const cv::Scalar kRejectColor(255, 255, 0);
constexpr int kShift = 4;  // sub-pixel drawing: coordinates in 1/16 px
constexpr double kOne = 1 << kShift;

cv::Point subpixel(double x, double y) {
  return {static_cast<int>(std::lround(x * kOne)), static_cast<int>(std::lround(y * kOne))};
}

void dashed_circle(cv::Mat& img, cv::Point2d c, double r, const cv::Scalar& color, int thickness) {
  constexpr int kDashes = 16;
  for (int i = 0; i < kDashes; ++i) {
    double a0 = 2 * M_PI * i / kDashes, a1 = a0 + M_PI / kDashes;
    cv::line(img, subpixel(c.x + r * std::cos(a0), c.y + r * std::sin(a0)),
             subpixel(c.x + r * std::cos(a1), c.y + r * std::sin(a1)), color, thickness,
             cv::LINE_AA, kShift);
  }
}

// Labels of --explain, short enough to sit beside a ring without covering
// its neighbours; mrt_reject_reason_name gives the full names.
const char* short_reason(mrt_reject_reason reason) {
  switch (reason) {
    case MRT_REJECT_NO_RING: return "no ring";
    case MRT_REJECT_RING_FAINT: return "faint";
    case MRT_REJECT_RING_OUTSIDE: return "outside";
    case MRT_REJECT_RING_BROKEN: return "broken";
    case MRT_REJECT_RADIUS: return "radius";
    case MRT_REJECT_RING_WIDTH: return "width";
    case MRT_REJECT_RING_SHAPE: return "shape";
    case MRT_REJECT_DISC_COLOURED: return "disc";
    case MRT_REJECT_NO_CONTRAST: return "contrast";
    case MRT_REJECT_NOT_A_MARKER: return "pattern";
    case MRT_REJECT_DUPLICATE: return "dup";
    default: return "other";
  }
}

// Text centred on `centre`, with a dark outline that keeps it readable on
// white discs and on the floor alike.
void outlined_label(cv::Mat& img, const std::string& text, cv::Point2d centre, double font, int thick,
                    const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, thick, &baseline);
  const cv::Point at(static_cast<int>(centre.x - ts.width / 2.0), static_cast<int>(centre.y + ts.height / 2.0));
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), thick + 2, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, font, color, thick, cv::LINE_AA);
}

// Where a marker's centre lands in the (cropped, scaled) output image:
// source pixel (0, 0) covers [0, scale) there.
cv::Point2d to_output(double x, double y, const cv::Rect& roi, int scale) {
  return {(x - roi.x + 0.5) * scale - 0.5, (y - roi.y + 0.5) * scale - 0.5};
}

// Also true for a position that is no number: OpenCV would get garbage.
bool off_image(const cv::Mat& img, cv::Point2d c, double r) {
  return !std::isfinite(c.x) || !std::isfinite(c.y) || c.x < -2 * r || c.y < -2 * r || c.x > img.cols + 2 * r ||
         c.y > img.rows + 2 * r;
}

void draw_pose(cv::Mat& out, const mrt_pose& p, cv::Point2d c, double r, int thick) {
  const bool low = p.confidence < kLowConfidence;
  const cv::Scalar ring = low ? kLowColor : kRingColor;
  if (low)
    dashed_circle(out, c, r, ring, thick);
  else
    cv::circle(out, subpixel(c.x, c.y), static_cast<int>(std::lround(r * kOne)), ring, thick, cv::LINE_AA,
               kShift);
  // No arrow where the heading is unknown: an arrow would claim one.
  const bool has_heading = std::isfinite(p.heading);
  if (has_heading) {
    const cv::Point2d tip(c.x + 1.4 * r * std::cos(p.heading), c.y + 1.4 * r * std::sin(p.heading));
    cv::arrowedLine(out, subpixel(c.x, c.y), subpixel(tip.x, tip.y), low ? kLowColor : kArrowColor, thick,
                    cv::LINE_AA, kShift, 0.25);
  }
  std::string label = p.id == MRT_ID_UNKNOWN ? "?" : std::to_string(p.id);
  if (low) {
    char b[16];
    std::snprintf(b, sizeof b, " (%.2f)", static_cast<double>(p.confidence));
    label += b;
  }
  // The label sits just behind the robot, where its heading arrow never
  // is; without a heading, below the ring.
  const cv::Point2d at = has_heading ? cv::Point2d(c.x - 1.3 * r * std::cos(p.heading),
                                                   c.y - 1.3 * r * std::sin(p.heading))
                                     : cv::Point2d(c.x, c.y + 1.3 * r);
  outlined_label(out, label, at, std::max(0.4, r / 25.0), thick, low ? kLowColor : cv::Scalar(255, 255, 255));
}

// A rejected cluster: a thin circle of its fitted radius, or a cross where
// no ring was fitted, and the reason beneath it.
void draw_rejection(cv::Mat& out, const mrt_rejection& x, cv::Point2d c, double r, double marker_r, int thick) {
  const int thin = std::max(1, thick / 2);
  if (r > 0) {
    cv::circle(out, subpixel(c.x, c.y), static_cast<int>(std::lround(r * kOne)), kRejectColor, thin, cv::LINE_AA,
               kShift);
  } else {
    const double arm = 0.3 * marker_r;
    cv::line(out, subpixel(c.x - arm, c.y - arm), subpixel(c.x + arm, c.y + arm), kRejectColor, thin, cv::LINE_AA,
             kShift);
    cv::line(out, subpixel(c.x - arm, c.y + arm), subpixel(c.x + arm, c.y - arm), kRejectColor, thin, cv::LINE_AA,
             kShift);
  }
  const double below = (r > 0 ? r : 0.3 * marker_r) + 0.35 * marker_r;
  std::string label = short_reason(x.reason);
  // A radius rejection is only useful with the radius it was fitted at.
  if (x.reason == MRT_REJECT_RADIUS && x.radius > 0) {
    char b[16];
    std::snprintf(b, sizeof b, " %.1f", static_cast<double>(x.radius));
    label += b;
  }
  outlined_label(out, label, {c.x, c.y + below}, std::max(0.35, marker_r / 32.0), thin, kRejectColor);
}

}  // namespace

int opencv_bayer_code(mrt_bayer bayer) {
  switch (bayer) {
    case MRT_BAYER_RGGB:
      return cv::COLOR_BayerBG2BGR;
    case MRT_BAYER_BGGR:
      return cv::COLOR_BayerRG2BGR;
    case MRT_BAYER_GBRG:
      return cv::COLOR_BayerGR2BGR;
    case MRT_BAYER_GRBG:
    default:
      return cv::COLOR_BayerGB2BGR;
  }
}

cv::Mat demosaic_frame(const Frame& frame, mrt_bayer bayer) {
  cv::Mat mosaic(frame.arena_height(), frame.arena_width(), CV_8UC1);
  if (frame.tiled()) {
    const int tw = frame.parts[0].width, th = frame.parts[0].height;
    for (int c = 0; c < 4; ++c) {
      cv::Mat tile(th, tw, CV_8UC1, const_cast<uint8_t*>(frame.parts[c].pixels.data()));
      tile.copyTo(mosaic(cv::Rect((c % 2) * tw, (c / 2) * th, tw, th)));
    }
  } else {
    cv::Mat(mosaic.rows, mosaic.cols, CV_8UC1, const_cast<uint8_t*>(frame.parts[0].pixels.data()))
        .copyTo(mosaic);
  }
  cv::Mat bgr;
  cv::cvtColor(mosaic, bgr, opencv_bayer_code(bayer));
  return bgr;
}

CameraGrid camera_grid(const Frame& frame) {
  CameraGrid g;
  g.columns = std::max(1, int(std::ceil(std::sqrt(double(frame.parts.size())))));
  for (const Mosaic& m : frame.parts) {
    g.cell_width = std::max(g.cell_width, m.width);
    g.cell_height = std::max(g.cell_height, m.height);
  }
  return g;
}

cv::Mat demosaic_cameras(const Frame& frame, const CameraGrid& grid, mrt_bayer bayer) {
  const int rows = int((frame.parts.size() + size_t(grid.columns) - 1) / size_t(grid.columns));
  cv::Mat canvas(rows * grid.cell_height, grid.columns * grid.cell_width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < frame.parts.size(); ++i) {
    const Mosaic& m = frame.parts[i];
    cv::Mat raw(m.height, m.width, CV_8UC1, const_cast<uint8_t*>(m.pixels.data())), bgr;
    // Each camera on its own: its Bayer phase starts at its own pixel (0, 0).
    cv::cvtColor(raw, bgr, opencv_bayer_code(bayer));
    const cv::Point o = grid.camera_origin(i);
    bgr.copyTo(canvas(cv::Rect(o.x, o.y, m.width, m.height)));
  }
  return canvas;
}

cv::Mat draw_overlay(const cv::Mat& bgr, const std::vector<mrt_pose>& poses, float radius_px,
                     const std::optional<CropRect>& crop, const std::vector<mrt_rejection>& rejections) {
  cv::Rect roi(0, 0, bgr.cols, bgr.rows);
  if (crop) roi &= cv::Rect(crop->x, crop->y, crop->width, crop->height);
  if (roi.empty()) roi = cv::Rect(0, 0, bgr.cols, bgr.rows);
  // Small crops are blown up (nearest neighbour: the pixels as they are)
  // until the longer side reaches ~512 px, so rings and labels are readable.
  const int scale = std::max(1, 512 / std::max(roi.width, roi.height));
  cv::Mat out;
  cv::resize(bgr(roi), out, cv::Size(), scale, scale, cv::INTER_NEAREST);
  const int thick = std::max(1, static_cast<int>(std::lround(radius_px * scale / 10.0)));
  const double marker_r = radius_px * scale;
  // Rejections first, so a found robot's ring stays on top where both meet.
  for (const mrt_rejection& x : rejections) {
    const cv::Point2d c = to_output(x.x, x.y, roi, scale);
    const double r = std::max(0.0f, x.radius) * scale;
    if (off_image(out, c, std::max(r, marker_r))) continue;
    draw_rejection(out, x, c, r, marker_r, thick);
  }
  for (const mrt_pose& p : poses) {
    const cv::Point2d c = to_output(p.x, p.y, roi, scale);
    // Each ring as fitted: lenses and camera heights make them differ.
    const double r = (p.radius > 0 ? p.radius : radius_px) * scale;
    if (off_image(out, c, r)) continue;
    draw_pose(out, p, c, r, thick);
  }
  return out;
}

bool OverlayWriter::open(const std::string& path, mrt_bayer bayer, float radius_px,
                         std::optional<CropRect> crop, bool explain, std::string& error) {
  path_ = path;
  bayer_ = bayer;
  if (radius_px > 0) radius_px_ = radius_px;
  crop_ = crop;
  explain_ = explain;
  const std::string ext = lower_extension(path);
  if (ext == ".mkv" || ext == ".avi") {
    video_ = true;
    fourcc_ = ext == ".mkv" ? cv::VideoWriter::fourcc('F', 'F', 'V', '1')
                            : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    return true;  // the video is opened on the first frame, when its size is known
  }
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) {
    error = path + ": cannot create overlay folder" + (ec ? ": " + ec.message() : "");
    return false;
  }
  return true;
}

void OverlayWriter::set_rig(const tools::RigCalibration& rig) {
  constexpr double kGridMm = 500, kStepMm = 25;
  const cv::Vec2d half = tools::field_half_extent_seen(rig);
  const double hx = std::ceil(half[0] / kGridMm) * kGridMm, hy = std::ceil(half[1] / kGridMm) * kGridMm;
  camera_ids_.clear();
  grids_.clear();
  for (const auto& cam : rig.cameras) {
    camera_ids_.push_back(cam.id);
    GridLines g;
    const cv::Rect2f image(0, 0, float(cam.image_width), float(cam.image_height));
    // Each grid line as short floor segments through the lens; a segment is
    // drawn when both ends land in the image.
    auto add_line = [&](cv::Point3d from, cv::Point3d to, bool axis) {
      const double length = cv::norm(to - from);
      const int n = std::max(1, int(std::ceil(length / kStepMm)));
      std::vector<cv::Point3d> pts;
      for (int i = 0; i <= n; ++i) pts.push_back(from + (to - from) * (double(i) / n));
      const std::vector<cv::Point2d> px = tools::project_field_points(cam, pts);
      for (size_t i = 1; i < px.size(); ++i) {
        const cv::Point2f a(px[i - 1]), b(px[i]);
        if (!image.contains(a) || !image.contains(b)) continue;
        (axis ? g.axes : g.lines).emplace_back(a, b);
      }
    };
    for (double x = -hx; x <= hx + 1e-9; x += kGridMm) add_line({x, -hy, 0}, {x, hy, 0}, std::fabs(x) < 1e-9);
    for (double y = -hy; y <= hy + 1e-9; y += kGridMm) add_line({-hx, y, 0}, {hx, y, 0}, std::fabs(y) < 1e-9);
    grids_.push_back(std::move(g));
  }
}

bool OverlayWriter::write(const Frame& frame, const FrameResult& result, std::string& error) {
  // The radius the frame was tracked with sizes the marks; it differs from
  // the option's where that was 0 (estimated).
  const float radius = result.info.radius_px > 0 ? result.info.radius_px : radius_px_;
  static const std::vector<mrt_rejection> kNone;
  cv::Mat img;
  if (frame.per_camera) {
    // Each camera's view in its grid cell, each pose in its camera's.
    const CameraGrid grid = camera_grid(frame);
    std::vector<mrt_pose> placed;
    for (mrt_pose p : result.poses) {
      const auto it = std::find(camera_ids_.begin(), camera_ids_.end(), p.camera);
      if (it == camera_ids_.end()) continue;
      const cv::Point o = grid.camera_origin(size_t(it - camera_ids_.begin()));
      p.x += float(o.x);
      p.y += float(o.y);
      placed.push_back(p);
    }
    cv::Mat views = demosaic_cameras(frame, grid, bayer_);
    // The field's 500 mm floor grid under the poses, the axes brighter.
    for (size_t i = 0; i < grids_.size(); ++i) {
      const cv::Point2f o(grid.camera_origin(i));
      for (const auto& [a, b] : grids_[i].lines) cv::line(views, a + o, b + o, cv::Scalar(0, 140, 200), 1, cv::LINE_AA);
      for (const auto& [a, b] : grids_[i].axes) cv::line(views, a + o, b + o, cv::Scalar(0, 220, 255), 2, cv::LINE_AA);
    }
    img = draw_overlay(views, placed, radius, crop_, kNone);
  } else {
    img = draw_overlay(demosaic_frame(frame, bayer_), result.poses, radius, crop_,
                       explain_ ? result.rejections : kNone);
  }
  if (!video_) {
    const std::string name = fs::path(frame.source).stem().string() + ".png";
    const fs::path target = fs::path(path_) / name;
    try {
      if (cv::imwrite(target.string(), img)) return true;
    } catch (const cv::Exception& e) {
      error = target.string() + ": cannot write overlay: " + e.what();
      return false;
    }
    error = target.string() + ": cannot write overlay";
    return false;
  }
  if (!writer_.isOpened()) {
    video_size_ = img.size();
    // 30 fps is only the playback rate; every recorded frame is kept.
    if (!writer_.open(path_, cv::CAP_FFMPEG, fourcc_, 30.0, video_size_, true)) {
      error = path_ + ": cannot open overlay video for writing (OpenCV without FFmpeg?)";
      return false;
    }
  }
  writer_.write(img);
  return true;
}

bool OverlayWriter::finish(std::string& error) {
  if (!video_ || !writer_.isOpened()) return true;
  writer_.release();
  // VideoWriter reports no encoder errors: an empty file is the only sign.
  std::error_code ec;
  if (fs::file_size(path_, ec) == 0 || ec) {
    error = path_ + ": the overlay video came out empty (encoder failed)";
    return false;
  }
  return true;
}

}  // namespace mrt::replay
