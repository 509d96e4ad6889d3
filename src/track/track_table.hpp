// The multi-robot filter: the table of tracks and one frame's step through
// it (predict, gate, associate, update, coast, start, end, IDs). The C API
// (src/api/filter.cpp) checks the input; this class takes it as valid.
#pragma once

#include <cstdint>
#include <vector>

#include "track/association.hpp"
#include "track/cv_kalman.hpp"
#include "track/filter_config.hpp"
#include "track/id_vote.hpp"

namespace mrt::track {

// One frame's pose, as the filter needs it.
struct Measurement {
  double x, y;
  double heading;  // NaN: none (position only)
  int id;          // -1: unknown
  int color;
  double confidence;
};

struct Track {
  uint32_t number = 0;
  int color = 0;
  CvAxis x, y, heading;
  bool has_heading = false;
  // x and y as they were after the last pose: the gate grows from them.
  CvAxis x_seen, y_seen;
  IdVote vote;
  double first_s = 0, last_seen_s = 0;
  uint32_t hits = 0;
  // The ID reported this frame after conflicts were settled, and its support.
  int reported_id = IdVote::kUnknown;
  double reported_support = 0;
};

class TrackTable {
 public:
  explicit TrackTable(const FilterConfig &config);

  // One frame's measurements at time_s (after the previous frame's).
  void update(const std::vector<Measurement> &frame, double time_s);

  const std::vector<Track> &tracks() const { return tracks_; }
  double time_s() const { return now_s_; }
  const FilterConfig &config() const { return config_; }
  bool confirmed(const Track &t) const { return t.hits >= uint32_t(config_.confirm_hits); }
  // Time a track may go unseen before it ends.
  double coast_limit(const Track &t) const { return confirmed(t) ? config_.coast_s : config_.tentative_coast_s; }
  // 1 when seen at the last update, falling linearly to 0 at the coast limit.
  double visibility(const Track &t) const;
  // Poses taken by reacquire_by_id since the table was made.
  uint64_t reacquired() const { return reacquired_; }

 private:
  void predict_all(double dt);
  void end_expired();
  void gate(const std::vector<Measurement> &frame);
  void start_track(const Measurement &m);
  void take(Track &t, const Measurement &m);
  void reacquire(const std::vector<Measurement> &frame);
  void take_after_bump(Track &t, const Measurement &m);
  void settle_ids();

  FilterConfig config_;
  IdVoteRules id_rules_;
  std::vector<Track> tracks_;
  uint32_t next_number_ = 1;
  uint64_t reacquired_ = 0;
  double now_s_ = 0;
  bool started_ = false;
  // Scratch, kept from frame to frame so a steady state does not allocate.
  // A pose as the gate reads it (gate()).
  struct GatePose {
    double x, y;
    uint32_t index;  // in the frame
    int color, id;
  };
  std::vector<GatePose> by_x_;
  std::vector<GatedPair> pairs_;
  std::vector<int> pose_of_track_, track_of_pose_;
  // A track that lost its held ID to a better supported one, and the ID it
  // would report instead (settle_ids()).
  struct RunnerUp {
    double minus_held_support;  // the order: strongest first
    uint32_t track;
    int id;
    double support;
  };
  std::vector<RunnerUp> runner_ups_;
  std::vector<int> track_of_id_;
  Association association_;
};

}  // namespace mrt::track
