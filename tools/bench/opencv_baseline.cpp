#include "opencv_baseline.hpp"

#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "decode/clustering.hpp"
#include "decode/decode_all.hpp"
#include "decode/mosaic_source.hpp"
#include "decode/opencv_reference.hpp"

namespace mrt::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

}  // namespace

OpenCvPipeline::OpenCvPipeline(const mrt_params& params, int decode_threads)
    : params_(params), decode_pool_(decode_threads) {
  decoder_.radius_px = params.radius_px;
  decoder_.bayer = params.bayer;
  decoder_.num_colors = params.num_colors;
}

std::vector<mrt::decode::DecodedPose> OpenCvPipeline::run(const uint8_t* mosaic, CvTimes& t) {
  const int w = params_.width, h = params_.height;
  const size_t stride = params_.stride > 0 ? static_cast<size_t>(params_.stride) : static_cast<size_t>(w);
  const cv::Mat raw(h, w, CV_8UC1, const_cast<uint8_t*>(mosaic), stride);
  const int colors = params_.num_colors == 2 ? 2 : 1;
  const int scale = params_.downscale ? 2 : 1;
  t = CvTimes{};

  const Clock::time_point start = Clock::now();
  Clock::time_point mark = start;
  cv::cvtColor(raw, bgr_, mrt::decode::opencv_bayer_to_bgr(params_.bayer));
  t.debayer_ms = ms_since(mark);
  cv::cvtColor(bgr_, hsv_, cv::COLOR_BGR2HSV);
  t.hsv_ms = ms_since(mark);
  for (int c = 0; c < colors; ++c) {
    const mrt_hsv_range& r = params_.colors[c];
    if (r.h_low <= r.h_high) {
      cv::inRange(hsv_, cv::Scalar(r.h_low, r.s_low, r.v_low), cv::Scalar(r.h_high, r.s_high, r.v_high),
                  mask_[c]);
    } else {
      // A hue box that wraps through 0 (red) is two boxes, OR-ed.
      cv::inRange(hsv_, cv::Scalar(r.h_low, r.s_low, r.v_low), cv::Scalar(179, r.s_high, r.v_high), lo_);
      cv::inRange(hsv_, cv::Scalar(0, r.s_low, r.v_low), cv::Scalar(r.h_high, r.s_high, r.v_high), hi_);
      cv::bitwise_or(lo_, hi_, mask_[c]);
    }
  }
  t.mask_ms = ms_since(mark);
  for (int c = 0; c < colors; ++c) {
    if (scale == 2)
      // INTER_NEAREST at exactly 1/2 keeps the even rows and columns: the
      // reference design's drop of odd ones.
      cv::resize(mask_[c], small_[c], cv::Size(w / 2, h / 2), 0, 0, cv::INTER_NEAREST);
    else
      small_[c] = mask_[c];
  }
  t.downscale_ms = ms_since(mark);
  for (int c = 0; c < colors; ++c) {
    cv::Sobel(small_[c], gx_, CV_16S, 1, 0, 3);
    cv::Sobel(small_[c], gy_, CV_16S, 0, 1, 3);
    // The reference's 1/8-normalised |Gx| + |Gy| >= threshold.
    cv::convertScaleAbs(gx_, ax_, 1.0 / 8.0);
    cv::convertScaleAbs(gy_, ay_, 1.0 / 8.0);
    cv::add(ax_, ay_, grad_);
    cv::threshold(grad_, edges_[c], params_.sobel_threshold - 1, 255, cv::THRESH_BINARY);
  }
  t.sobel_ms = ms_since(mark);

  const double r = params_.radius_px / scale;
  std::vector<mrt::decode::Cluster> clusters;
  for (int c = 0; c < colors; ++c) {
    std::vector<cv::Vec3f> circles;
    // On the edge image, as the reference design votes on Sobel edges; the
    // Canny inside HOUGH_GRADIENT then finds both sides of each outline, whose
    // gradients still point through the ring centre. Markers are >= 2R apart.
    // Accumulator threshold 8: on rendered 1024..4096 px sets it found every
    // marker (10 and up began to miss some), and the decoder rejects the extras.
    cv::HoughCircles(edges_[c], circles, cv::HOUGH_GRADIENT, 1.0, 1.2 * r, 100.0, 8.0,
                     static_cast<int>(std::floor(0.7 * r)), static_cast<int>(std::ceil(1.3 * r)));
    for (const cv::Vec3f& ci : circles)
      clusters.push_back({ci[0] * scale, ci[1] * scale, c, 1, 0});
  }
  t.hough_ms = ms_since(mark);
  t.circles = static_cast<int>(clusters.size());

  const mrt::decode::MosaicSource src(mosaic, w, h, stride);
  std::vector<mrt::decode::DecodedPose> poses =
      mrt::decode::decode_all(src, decoder_, clusters, decode_pool_).poses;
  t.decode_ms = ms_since(mark);
  t.total_ms = std::chrono::duration<double, std::milli>(mark - start).count();
  return poses;
}

OpenCvSetRunner::OpenCvSetRunner(const FrameSet& set, const BenchOptions& o, int decode_threads)
    : set_(set), pipe_(params_for(set), decode_threads), scored_(set.frames.size(), false) {
  CvTimes t;
  for (int i = 0; i < o.warmup; ++i) pipe_.run(set.frames[i % set.frames.size()].mosaic.data(), t);
}

void OpenCvSetRunner::rep(int i) {
  const size_t fi = static_cast<size_t>(i) % set_.frames.size();
  CvTimes t;
  const std::vector<mrt::decode::DecodedPose> poses = pipe_.run(set_.frames[fi].mosaic.data(), t);
  total_.push_back(t.total_ms);
  sums_.debayer_ms += t.debayer_ms;
  sums_.hsv_ms += t.hsv_ms;
  sums_.mask_ms += t.mask_ms;
  sums_.downscale_ms += t.downscale_ms;
  sums_.sobel_ms += t.sobel_ms;
  sums_.hough_ms += t.hough_ms;
  sums_.decode_ms += t.decode_ms;
  sums_.circles += t.circles;
  if (!scored_[fi]) {
    scored_[fi] = true;
    std::vector<mrt::tools::ScoredPose> sp;
    for (const auto& p : poses) sp.push_back({p.id, p.x, p.y, p.heading, true});
    scorer_.add_frame(set_.frames[fi].truth, sp);
  }
}

OpenCvResult OpenCvSetRunner::result() const {
  const double n = std::max<size_t>(total_.size(), 1);
  OpenCvResult r;
  r.debayer_ms = sums_.debayer_ms / n;
  r.hsv_ms = sums_.hsv_ms / n;
  r.mask_ms = sums_.mask_ms / n;
  r.downscale_ms = sums_.downscale_ms / n;
  r.sobel_ms = sums_.sobel_ms / n;
  r.hough_ms = sums_.hough_ms / n;
  r.decode_ms = sums_.decode_ms / n;
  r.circles = sums_.circles / n;
  r.total_ms = summarize(total_);
  r.accuracy = scorer_.summary();
  return r;
}

}  // namespace mrt::bench
