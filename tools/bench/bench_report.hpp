// The report of a run: a table for people, one JSON object for scripts.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "bench_results.hpp"

namespace mrt::bench {

// A ratio the issue sets a target for, from two measured sets.
struct Ratio {
  std::string what, numerator, denominator;  // set names
  double latency = 0;  // end-to-end latency ratio
  double device = 0;   // sum of device stages ratio
  double target = 0;   // pass when latency <= target
  bool pass() const { return latency <= target; }
};

struct FpgaComparison {
  std::string set;
  double latency_fps = 0;     // 1000 / mean latency
  double best_fps = 0;        // best in-flight throughput
  int best_inflight = 1;
  double reference_fps = 154; // REFERENCE.md: Virtex-4, 2048 x 2048, 4 streams
};

struct Ratios {
  std::optional<Ratio> robots_256_over_64;  // 2048x256 / 2048x64, target 1.3
  std::optional<Ratio> size_4096_over_2048; // 4096x64 / 2048x64, target 4.3
  std::optional<FpgaComparison> fpga;       // 2048x64
};

Ratios compute_ratios(const BenchRun& run);

void print_table(std::ostream& out, const BenchRun& run);
// One line, no trailing newline.
std::string format_json(const BenchRun& run);

}  // namespace mrt::bench
