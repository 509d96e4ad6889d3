// When a test may skip for a missing optional dependency, and a probe of
// the FFV1 codec that does not go through the code under test.
//
// A skip is a failure unless MRT_ALLOW_SKIP names it (a comma-separated
// list, e.g. MRT_ALLOW_SKIP=ffv1,score): in CI a missing codec or a missing
// score.py must be seen, not pass quietly.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace mrt_skip {

// Whether MRT_ALLOW_SKIP lists `what`.
inline bool allowed(const std::string &what) {
  const char *env = std::getenv("MRT_ALLOW_SKIP");
  if (!env) return false;
  std::istringstream in(env);
  for (std::string item; std::getline(in, item, ',');)
    if (item == what) return true;
  return false;
}

// OpenCV's FFmpeg backend writes FFV1 (gray or colour) and reads the frames
// back: probed with cv::VideoWriter / cv::VideoCapture directly, once per
// colour mode.
inline bool ffv1_works(bool color) {
  static int cached[2] = {-1, -1};
  int &c = cached[color ? 1 : 0];
  if (c >= 0) return c == 1;
  static std::atomic<int> counter{0};
  const auto path = std::filesystem::temp_directory_path() /
                    ("mrt-ffv1-probe-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".mkv");
  int frames = 0;
  {
    cv::VideoWriter wr(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                       cv::Size(32, 16), color);
    if (wr.isOpened()) {
      cv::Mat m(16, 32, color ? CV_8UC3 : CV_8UC1, cv::Scalar::all(77));
      for (int i = 0; i < 2; ++i) wr.write(m);
      wr.release();
      cv::VideoCapture cap(path.string(), cv::CAP_FFMPEG);
      cv::Mat back;
      while (cap.isOpened() && cap.read(back)) ++frames;
    }
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  c = frames == 2;
  return c == 1;
}

}  // namespace mrt_skip

// Skips the rest of the test case when MRT_ALLOW_SKIP lists `what`, fails it
// otherwise.
#define MRT_SKIP_OR_FAIL(what, message)                                                   \
  do {                                                                                    \
    if (mrt_skip::allowed(what)) {                                                        \
      WARN(message << " (skipped: MRT_ALLOW_SKIP lists " << what << ")");                 \
      return;                                                                             \
    }                                                                                     \
    FAIL(message << " (set MRT_ALLOW_SKIP=" << what << " to allow skipping this)");       \
  } while (0)
