// The pipeline a user would build from OpenCV on the CPU instead of mrt:
// cvtColor Bayer -> BGR -> HSV, inRange (two ranges OR-ed for a hue that
// wraps), 2x nearest downscale, Sobel + threshold, HoughCircles, then mrt's
// own per-robot decoder on each circle. Timed stage by stage.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "bench_frames.hpp"
#include "bench_results.hpp"
#include "decode/pose_decoder.hpp"
#include "decode/worker_pool.hpp"
#include "mrt/mrt.h"

namespace mrt::bench {

struct CvTimes {
  double debayer_ms = 0, hsv_ms = 0, mask_ms = 0, downscale_ms = 0;
  double sobel_ms = 0, hough_ms = 0, decode_ms = 0, total_ms = 0;
  double segment_ms() const { return debayer_ms + hsv_ms + mask_ms + downscale_ms; }
  int circles = 0;
};

class OpenCvPipeline {
 public:
  // Uses the same colour boxes, radius, downscale, Sobel threshold and decode
  // thread count as the mrt tracker made from `params`.
  OpenCvPipeline(const mrt_params& params, int decode_threads);

  std::vector<mrt::decode::DecodedPose> run(const uint8_t* mosaic, CvTimes& times);

 private:
  mrt_params params_;
  // The tracker's kind of decode pool: both pipelines pay the same decode.
  mrt::decode::WorkerPool decode_pool_;
  mrt::decode::DecoderConfig decoder_;
  // Kept between frames so the timing excludes reallocation, as mrt's
  // tracker keeps its device buffers.
  cv::Mat bgr_, hsv_, lo_, hi_, mask_[2], small_[2], gx_, gy_, ax_, ay_, grad_, edges_[2];
};

// Times the pipeline on a set's frames one repetition at a time (so the
// caller can interleave it with mrt and the other sets), after
// `options.warmup` untimed frames, and scores each distinct frame once.
class OpenCvSetRunner {
 public:
  OpenCvSetRunner(const FrameSet& set, const BenchOptions& options, int decode_threads);
  void rep(int i);
  OpenCvResult result() const;

 private:
  const FrameSet& set_;
  OpenCvPipeline pipe_;
  OpenCvResult sums_;  // stage sums; divided by the count in result()
  std::vector<double> total_;
  std::vector<bool> scored_;
  mrt::tools::Scorer scorer_;
};

}  // namespace mrt::bench
