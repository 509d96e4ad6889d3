#include "track_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace mrt::track::testing {

void TrackScorer::add(int frame, const std::vector<RobotTruth> &truth, const std::vector<bool> &hidden,
                      const std::vector<bool> &detected, const std::vector<int> &ids, const std::vector<mrt_track> &tracks) {
  // Nearest pairs first, one-to-one, within 0.5 R (score_tracks.py).
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < truth.size(); ++i)
    for (size_t j = 0; j < tracks.size(); ++j) {
      const double d = std::hypot(tracks[j].x - truth[i].x, tracks[j].y - truth[i].y);
      if (d <= 0.5 * radius_px_) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<long> match(truth.size(), -1);
  std::vector<char> used(tracks.size(), 0);
  for (const auto &[d, i, j] : pairs)
    if (match[i] < 0 && !used[j]) {
      match[i] = long(j);
      used[j] = 1;
    }
  for (size_t i = 0; i < truth.size(); ++i) {
    const RobotTruth &r = truth[i];
    ++score_.robot_frames;
    if (hidden[i]) ++score_.hidden_frames;
    if (match[i] < 0) {
      if (score_.was_confirmed[r.index] && !hidden[i]) ++score_.lost;
      continue;
    }
    const mrt_track &t = tracks[size_t(match[i])];
    ++score_.covered;
    if (hidden[i]) ++score_.hidden_covered;
    if (t.id == ids[i]) ++score_.id_correct;
    auto last = score_.last_track.find(r.index);
    if (last != score_.last_track.end() && last->second != t.track) ++score_.id_switches;
    score_.last_track[r.index] = t.track;
    if (t.confirmed) score_.was_confirmed[r.index] = true;
    if (frame >= warmup_frames_ && !hidden[i]) {
      score_.position_errors.push_back(std::hypot(t.x - r.x, t.y - r.y));
      if (detected[i]) score_.detected_position_errors.push_back(score_.position_errors.back());
      score_.velocity_errors.push_back(std::hypot(t.vx - r.vx, t.vy - r.vy));
      score_.speeds.push_back(std::hypot(r.vx, r.vy));
    }
  }
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, size_t(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

double rms(const std::vector<double> &values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0 : std::sqrt(sum / double(values.size()));
}

}  // namespace mrt::track::testing
