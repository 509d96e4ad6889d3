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
  for (Track &t : tracks_) {
    t.x.predict(dt, config_.acceleration_noise);
    t.y.predict(dt, config_.acceleration_noise);
    if (t.has_heading) t.heading.predict(dt, config_.angular_acceleration_noise);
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
// Its cost is the pair's negative log-likelihood, plus the ID mismatch.
void TrackTable::gate(const std::vector<Measurement> &frame) {
  pairs_.clear();
  by_x_.resize(frame.size());
  for (uint32_t i = 0; i < frame.size(); ++i) by_x_[i] = i;
  std::sort(by_x_.begin(), by_x_.end(), [&](uint32_t a, uint32_t b) { return frame[a].x < frame[b].x; });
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
    const double log_det = std::log(sx * sy);
    const int held = t.vote.held();
    auto first = std::lower_bound(by_x_.begin(), by_x_.end(), t.x.value - reach,
                                  [&](uint32_t i, double x) { return frame[i].x < x; });
    for (auto it = first; it != by_x_.end() && frame[*it].x <= t.x.value + reach; ++it) {
      const Measurement &m = frame[*it];
      if (m.color != t.color) continue;  // a ring's colour is the robot's
      const double dx = m.x - t.x.value, dy = m.y - t.y.value;
      if (dx * dx + dy * dy > reach * reach) continue;
      double cost = dx * dx / sx + dy * dy / sy + log_det;
      if (m.id != IdVote::kUnknown && held != IdVote::kUnknown && m.id != held) cost += config_.id_mismatch_cost;
      pairs_.push_back(GatedPair{ti, *it, std::min(cost, 0.5 * FilterConfig::kMissCost)});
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

// An ID held by two tracks goes to the better supported one; the other
// reports its next best ID if no one holds that, else none.
void TrackTable::settle_ids() {
  constexpr int kIds = 128;  // 0..63 red, 64..127 blue
  std::array<int, kIds> owner;
  owner.fill(-1);
  for (Track &t : tracks_) {
    t.reported_id = IdVote::kUnknown;
    t.reported_support = 0;
  }
  // The usual frame: no two tracks hold one ID. Then every track reports
  // the ID it holds, in any order, and no track is left to take a runner-up
  // (the sort below, 12 % of the filter's instructions at 256 robots, only
  // orders conflicts).
  bool conflict = false;
  for (uint32_t i = 0; i < tracks_.size() && !conflict; ++i) {
    const int held = tracks_[i].vote.held();
    if (held == IdVote::kUnknown || held >= kIds) continue;
    conflict = owner[size_t(held)] >= 0;
    owner[size_t(held)] = int(i);
  }
  if (!conflict) {
    for (Track &t : tracks_) {
      const int held = t.vote.held();
      if (held == IdVote::kUnknown || held >= kIds) continue;
      t.reported_id = held;
      t.reported_support = t.vote.support(held);
    }
    return;
  }
  owner.fill(-1);
  // Tracks by their held ID's support, strongest first (ties by table order).
  id_order_.resize(tracks_.size());
  for (uint32_t i = 0; i < tracks_.size(); ++i) id_order_[i] = {-tracks_[i].vote.support(tracks_[i].vote.held()), i};
  std::sort(id_order_.begin(), id_order_.end());
  for (const auto &[minus_support, i] : id_order_) {
    Track &t = tracks_[i];
    const int held = t.vote.held();
    if (held == IdVote::kUnknown || held >= kIds || owner[size_t(held)] >= 0) continue;
    owner[size_t(held)] = int(i);
    t.reported_id = held;
    t.reported_support = t.vote.support(held);
  }
  for (const auto &[minus_support, i] : id_order_) {
    Track &t = tracks_[i];
    if (t.vote.held() == IdVote::kUnknown || t.reported_id != IdVote::kUnknown) continue;
    double support = 0;
    const int other = t.vote.runner_up(t.vote.held(), config_.id_min_support, support);
    if (other == IdVote::kUnknown || other >= kIds || owner[size_t(other)] >= 0) continue;
    owner[size_t(other)] = int(i);
    t.reported_id = other;
    t.reported_support = support;
  }
}

void TrackTable::update(const std::vector<Measurement> &frame, double time_s) {
  const double dt = started_ ? time_s - now_s_ : 0.0;
  now_s_ = time_s;
  started_ = true;
  if (dt > 0) predict_all(dt);
  end_expired();
  gate(frame);
  association_.assign(uint32_t(tracks_.size()), uint32_t(frame.size()), pairs_, pose_of_track_, track_of_pose_);
  for (size_t ti = 0; ti < tracks_.size(); ++ti)
    if (pose_of_track_[ti] >= 0) take(tracks_[ti], frame[size_t(pose_of_track_[ti])]);
  if (config_.reacquire_by_id) reacquire(frame);
  for (size_t pi = 0; pi < frame.size(); ++pi)
    if (track_of_pose_[pi] < 0 && tracks_.size() < config_.max_tracks) start_track(frame[pi]);
  settle_ids();
}

}  // namespace mrt::track
