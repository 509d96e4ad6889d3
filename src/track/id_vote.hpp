// A track's ID: a vote of its poses' read IDs, each weighted by the pose's
// confidence and decaying with the vote's memory time. Unknown IDs (-1) add
// nothing, and the held ID changes only to one whose support is a set
// multiple of its own, so neither a single misread nor a run of unreadable
// barcodes moves it. The few IDs a track has been read as are kept in a
// small fixed array (a robot's misreads are rare), the weakest replaced.
#pragma once

#include <array>

namespace mrt::track {

struct IdVoteRules {
  double memory_s;     // decay time constant
  double min_support;  // support an ID needs to be held at all
  double switch_ratio; // a challenger needs this many times the held ID's support
};

class IdVote {
 public:
  static constexpr int kUnknown = -1;

  // The factor a support keeps over dt seconds (one exp for a whole frame).
  static double keep_over(double dt, const IdVoteRules &rules);
  // Multiplies every support by keep (keep_over's).
  void decay(double keep);
  // Adds one pose's read (kUnknown adds nothing), then re-elects.
  void add(int id, double confidence, const IdVoteRules &rules);

  int held() const { return held_; }
  double support(int id) const;
  // The best-supported ID other than `except` with at least min_support
  // (kUnknown if none), and its support.
  int runner_up(int except, double min_support, double &support_out) const;

 private:
  struct Entry {
    int id = kUnknown;
    double support = 0;
  };
  static constexpr int kEntries = 4;
  std::array<Entry, kEntries> entries_{};
  int held_ = kUnknown;
};

}  // namespace mrt::track
