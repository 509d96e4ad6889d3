// Pose output: JSON lines (shared/MARKER.md) or CSV, to stdout or to a file
// that appears under its name only once the replay succeeded.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "frame_result.hpp"
#include "mrt/mrt.h"

namespace mrt::replay {

// Decimals of the written coordinates and headings. Scoring uses the values
// as written (as_written) so --truth agrees with score.py run on the output.
constexpr int kPositionDecimals = 3;
constexpr int kHeadingDecimals = 4;
// Field mm: 1/100 mm, far below a calibrated rig's accuracy.
constexpr int kFieldDecimals = 2;
double as_written(double value, int decimals);

// {"frame": 0, "source": "000000.pgm", "robots": [...], "radius_px": 13.00,
//  "rejected": {"no ring": 2}, "flags": 0, "ms": 1.234}
// radius_px is null while an estimated radius is still unknown; "rejected"
// holds only the reasons that occurred and is left out when none did.
std::string format_json_line(const FrameResult& r);
// One row per robot; a frame without robots gives no rows.
std::string format_csv_rows(const FrameResult& r);
std::string csv_header();

class PoseWriter {
 public:
  PoseWriter() = default;
  PoseWriter(const PoseWriter&) = delete;
  PoseWriter& operator=(const PoseWriter&) = delete;
  // Removes the temporary file unless commit() succeeded.
  ~PoseWriter();

  // path "" writes to stdout. A file is written as PATH.tmp.PID first.
  bool open(const std::string& path, bool csv, std::string& error);
  bool write(const FrameResult& r, std::string& error);
  // Flushes, and renames the temporary file to its final name.
  bool commit(std::string& error);

 private:
  bool put(const std::string& text, std::string& error);

  FILE* out_ = nullptr;
  bool owns_file_ = false;
  bool csv_ = false;
  std::string path_, temp_path_;
};

}  // namespace mrt::replay
