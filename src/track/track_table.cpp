#include "track/track_table.hpp"

#include <algorithm>
#include <cstddef>
#include <array>
#include <cmath>

namespace mrt::track {

TrackTable::TrackTable(const FilterConfig &config)
    : config_(config), id_rules_{config.id_memory_s, config.id_min_support, config.id_switch_ratio} {}

double TrackTable::visibility(const Track &t) const {
  return std::clamp(1.0 - (now_s_ - t.last_seen_s) / coast_limit(t), 0.0, 1.0);
}

void TrackTable::predict_all(double dt) {
  const double keep = IdVote::keep_over(dt, id_rules_);
  const CvAxis::Step position_step(dt, config_.acceleration_noise);
  const CvAxis::Step heading_step(dt, config_.angular_acceleration_noise);
  for (Track &t : tracks_) {
    t.x.predict(position_step);
    t.y.predict(position_step);
    if (t.has_heading) t.heading.predict(heading_step);
    t.vote.decay(keep);
  }
}

void TrackTable::end_expired() {
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track &t) { return now_s_ - t.last_seen_s > coast_limit(t); }),
                tracks_.end());
}

// Every (track, pose) pair a robot could make: the pose lies within the
// distance the largest acceleration takes the robot off its predicted path
// since it was last seen (at most the predicted step and the largest
// speed's step), plus gate_sigmas of the prediction's and the
// pose's noise (a track of one pose has a rate variance of
// (max_speed / gate_sigmas)^2, so its gate holds the largest speed's step).
// Its cost is the pair's squared Mahalanobis distance, plus the ID
// mismatch; with the track's log determinant (update()) it is the pair's
// negative log-likelihood.
void TrackTable::gate(const std::vector<Measurement> &frame) {
  pairs_.clear();
  // The poses by x, with what the gate reads of them side by side: the
  // search and the scan below read one array in order. (A hashed grid of
  // cells twice the median reach read 3 poses a track instead of 12 on
  // bench_filter's world, whose parked robots share columns, but its
  // build and cell lookups cost more: 140 k instructions a frame against
  // 119 k at 256 robots.)
  by_x_.resize(frame.size());
  for (uint32_t i = 0; i < frame.size(); ++i) by_x_[i] = GatePose{frame[i].x, frame[i].y, i, frame[i].color, frame[i].id};
  std::sort(by_x_.begin(), by_x_.end(), [](const GatePose &a, const GatePose &b) { return a.x < b.x; });
  const double meas_var = config_.position_noise * config_.position_noise;
  for (uint32_t ti = 0; ti < tracks_.size(); ++ti) {
    const Track &t = tracks_[ti];
    const double unseen = now_s_ - t.last_seen_s;
    const double spread = std::max(t.x_seen.predicted_var(unseen), t.y_seen.predicted_var(unseen)) + meas_var;
    // A bump can reverse a robot within a frame, but no robot can end up
    // further from its prediction than the predicted step plus its own
    // largest step.
    const double swerve = std::min(0.5 * config_.max_acceleration * unseen * unseen,
                                   (std::sqrt(t.x.rate * t.x.rate + t.y.rate * t.y.rate) + config_.max_speed) * unseen);
    const double reach = swerve + config_.gate_sigmas * std::sqrt(spread);
    const double sx = t.x.innovation_var(meas_var), sy = t.y.innovation_var(meas_var);
    const int held = t.vote.held();
    auto it = std::lower_bound(by_x_.begin(), by_x_.end(), t.x.value - reach,
                               [](const GatePose &p, double x) { return p.x < x; });
    for (; it != by_x_.end() && it->x <= t.x.value + reach; ++it) {
      if (it->color != t.color) continue;  // a ring's colour is the robot's
      const double dx = it->x - t.x.value, dy = it->y - t.y.value;
      if (dx * dx + dy * dy > reach * reach) continue;
      double cost = dx * dx / sx + dy * dy / sy;
      if (it->id != IdVote::kUnknown && held != IdVote::kUnknown && it->id != held) cost += config_.id_mismatch_cost;
      pairs_.push_back(GatedPair{ti, it->index, cost});
    }
  }
}

void TrackTable::take(Track &t, const Measurement &m) {
  const double meas_var = config_.position_noise * config_.position_noise;
  t.x.update(m.x, meas_var, false);
  t.y.update(m.y, meas_var, false);
  if (!std::isnan(m.heading)) {
    const double heading_var = config_.heading_noise * config_.heading_noise;
    if (t.has_heading) {
      t.heading.update(m.heading, heading_var, true);
    } else {
      t.heading.start(m.heading, heading_var, config_.initial_angular_speed * config_.initial_angular_speed);
      t.has_heading = true;
    }
  }
  t.vote.add(m.id, m.confidence, id_rules_);
  t.x_seen = t.x;
  t.y_seen = t.y;
  t.last_seen_s = now_s_;
  ++t.hits;
}

// A pose taken after a bump (reacquire): the track's velocity before it
// says nothing of the one after, so the axes restart at the pose with the
// step since the last pose as their rate and a new track's rate variance;
// the next poses settle it. Heading, ID vote and the track number carry on.
void TrackTable::take_after_bump(Track &t, const Measurement &m) {
  const double meas_var = config_.position_noise * config_.position_noise;
  const double rate_rms = config_.max_speed / config_.gate_sigmas;
  const double unseen = now_s_ - t.last_seen_s;
  const double vx = unseen > 0 ? (m.x - t.x_seen.value) / unseen : 0.0;
  const double vy = unseen > 0 ? (m.y - t.y_seen.value) / unseen : 0.0;
  t.x.start(m.x, meas_var, rate_rms * rate_rms);
  t.y.start(m.y, meas_var, rate_rms * rate_rms);
  t.x.rate = vx;
  t.y.rate = vy;
  // take() updates on top of the restart: a zero innovation in position.
  take(t, m);
}

// Tracks the gates left without a pose, reacquired by the ID they report
// (see FilterConfig::reacquire_by_id).
void TrackTable::reacquire(const std::vector<Measurement> &frame) {
  constexpr int kIds = 128;  // 0..63 red, 64..127 blue
  track_of_id_.assign(kIds, -1);
  bool any = false;
  for (size_t ti = 0; ti < tracks_.size(); ++ti) {
    const Track &t = tracks_[ti];
    if (pose_of_track_[ti] >= 0 || t.reported_id < 0 || t.reported_id >= kIds || !confirmed(t)) continue;
    track_of_id_[size_t(t.reported_id)] = int(ti);
    any = true;
  }
  if (!any) return;
  const double meas_sd = config_.position_noise;
  for (size_t pi = 0; pi < frame.size(); ++pi) {
    const Measurement &m = frame[pi];
    if (track_of_pose_[pi] >= 0 || m.id < 0 || m.id >= kIds) continue;
    const int ti = track_of_id_[size_t(m.id)];
    if (ti < 0 || pose_of_track_[size_t(ti)] >= 0) continue;
    Track &t = tracks_[size_t(ti)];
    if (m.color != t.color) continue;
    const double unseen = now_s_ - t.last_seen_s;
    const double reach = config_.max_speed * unseen + config_.gate_sigmas * 2 * meas_sd;
    if (std::hypot(m.x - t.x_seen.value, m.y - t.y_seen.value) > reach) continue;
    take_after_bump(t, m);
    pose_of_track_[size_t(ti)] = int(pi);
    track_of_pose_[pi] = ti;
    ++reacquired_;
  }
}

void TrackTable::start_track(const Measurement &m) {
  Track t;
  t.number = next_number_++;
  t.color = m.color;
  const double meas_var = config_.position_noise * config_.position_noise;
  const double rate_rms = config_.max_speed / config_.gate_sigmas;
  t.x.start(m.x, meas_var, rate_rms * rate_rms);
  t.y.start(m.y, meas_var, rate_rms * rate_rms);
  if (!std::isnan(m.heading)) {
    const double heading_var = config_.heading_noise * config_.heading_noise;
    t.heading.start(m.heading, heading_var, config_.initial_angular_speed * config_.initial_angular_speed);
    t.has_heading = true;
  }
  t.vote.add(m.id, m.confidence, id_rules_);
  t.x_seen = t.x;
  t.y_seen = t.y;
  t.first_s = t.last_seen_s = now_s_;
  t.hits = 1;
  tracks_.push_back(t);
}

// An ID held by two tracks goes to the better supported one (the first in
// the table on a tie); the other reports its next best ID if no one holds
// that, else none. Losers take their next best IDs strongest first. At 256
// robots the marker's 128 IDs have two holders each, so this runs every
// frame: one pass picks each ID's holder, and only the losers that have a
// next best ID are sorted (a sort of all tracks by support took 12 % of
// the filter's instructions).
void TrackTable::settle_ids() {
  constexpr int kIds = 128;  // 0..63 red, 64..127 blue
  std::array<int, kIds> owner;
  std::array<double, kIds> owner_support;
  owner.fill(-1);
  bool conflict = false;
  for (uint32_t i = 0; i < tracks_.size(); ++i) {
    Track &t = tracks_[i];
    t.reported_id = IdVote::kUnknown;
    t.reported_support = 0;
    const int held = t.vote.held();
    if (held == IdVote::kUnknown || held >= kIds) continue;
    const double support = t.vote.support(held);
    int &o = owner[size_t(held)];
    if (o >= 0) {
      conflict = true;
      if (!(support > owner_support[size_t(held)])) continue;
    }
    o = int(i);
    owner_support[size_t(held)] = support;
  }
  for (int id = 0; id < kIds; ++id)
    if (owner[size_t(id)] >= 0) {
      Track &t = tracks_[size_t(owner[size_t(id)])];
      t.reported_id = id;
      t.reported_support = owner_support[size_t(id)];
    }
  if (!conflict) return;
  runner_ups_.clear();
  for (uint32_t i = 0; i < tracks_.size(); ++i) {
    const Track &t = tracks_[i];
    const int held = t.vote.held();
    if (held == IdVote::kUnknown || held >= kIds || owner[size_t(held)] == int(i)) continue;
    double support = 0;
    const int other = t.vote.runner_up(held, config_.id_min_support, support);
    if (other == IdVote::kUnknown || other >= kIds) continue;
    runner_ups_.push_back(RunnerUp{-t.vote.support(held), i, other, support});
  }
  std::sort(runner_ups_.begin(), runner_ups_.end(), [](const RunnerUp &a, const RunnerUp &b) {
    return a.minus_held_support != b.minus_held_support ? a.minus_held_support < b.minus_held_support
                                                        : a.track < b.track;
  });
  for (const RunnerUp &r : runner_ups_) {
    if (owner[size_t(r.id)] >= 0) continue;
    owner[size_t(r.id)] = int(r.track);
    tracks_[r.track].reported_id = r.id;
    tracks_[r.track].reported_support = r.support;
  }
}

void TrackTable::update(const std::vector<Measurement> &frame, double time_s) {
  const double dt = started_ ? time_s - now_s_ : 0.0;
  now_s_ = time_s;
  started_ = true;
  if (dt > 0) predict_all(dt);
  end_expired();
  gate(frame);
  // A pair's cost is its negative log-likelihood; the log determinant of
  // its track's innovation covariance is the part all of the track's pairs
  // share, made only for tracks whose pairs compete (a log per track and
  // frame was 4 % of the filter's instructions).
  const double meas_var = config_.position_noise * config_.position_noise;
  const auto log_det = [&](uint32_t ti) {
    const Track &t = tracks_[ti];
    return std::log(t.x.innovation_var(meas_var) * t.y.innovation_var(meas_var));
  };
  association_.assign(uint32_t(tracks_.size()), uint32_t(frame.size()), pairs_, log_det, pose_of_track_,
                      track_of_pose_);
  for (size_t ti = 0; ti < tracks_.size(); ++ti)
    if (pose_of_track_[ti] >= 0) take(tracks_[ti], frame[size_t(pose_of_track_[ti])]);
  if (config_.reacquire_by_id) reacquire(frame);
  for (size_t pi = 0; pi < frame.size(); ++pi)
    if (track_of_pose_[pi] < 0 && tracks_.size() < config_.max_tracks) start_track(frame[pi]);
  settle_ids();
}

}  // namespace mrt::track
