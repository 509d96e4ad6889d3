#include "pose_score.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace mrt::tools {
namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double mean_or_zero(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(std::max<size_t>(1, v.size()));
}

}  // namespace

std::vector<PoseMatch> match_poses(const std::vector<TruthRobot>& truth,
                                   const std::vector<ScoredPose>& poses, double max_dist) {
  std::vector<std::tuple<double, int, int>> pairs;
  for (size_t i = 0; i < truth.size(); ++i)
    for (size_t j = 0; j < poses.size(); ++j) {
      double d = std::hypot(truth[i].x - poses[j].x, truth[i].y - poses[j].y);
      if (d <= max_dist) pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used_t(truth.size(), 0), used_p(poses.size(), 0);
  std::vector<PoseMatch> out;
  for (const auto& [d, i, j] : pairs) {
    if (used_t[i] || used_p[j]) continue;
    used_t[i] = used_p[j] = 1;
    out.push_back({i, j, d});
  }
  return out;
}

FrameScore Scorer::add_frame(const Truth& truth, const std::vector<ScoredPose>& poses) {
  FrameScore fs;
  fs.matches = match_poses(truth.robots, poses, 0.5 * truth.radius_px);
  fs.tp = static_cast<int>(fs.matches.size());
  fs.fp = static_cast<int>(poses.size()) - fs.tp;
  fs.fn = static_cast<int>(truth.robots.size()) - fs.tp;
  tp_ += fs.tp;
  fp_ += fs.fp;
  fn_ += fs.fn;
  ++frames_;
  per_p_.push_back(fs.tp + fs.fp ? static_cast<double>(fs.tp) / (fs.tp + fs.fp) : 1.0);
  per_r_.push_back(fs.tp + fs.fn ? static_cast<double>(fs.tp) / (fs.tp + fs.fn) : 1.0);
  for (const PoseMatch& m : fs.matches) {
    const TruthRobot& g = truth.robots[m.truth_index];
    const ScoredPose& d = poses[m.pose_index];
    pos2_.push_back(m.distance * m.distance);
    if (d.id < 0)
      ++fs.id_unknown;
    else if (d.id == g.id)
      ++fs.id_correct;
    else
      ++fs.id_wrong;
    if (d.has_heading) {
      double e = wrap(d.heading - g.heading);
      head2_.push_back(e * e);
    }
  }
  idok_ += fs.id_correct;
  idunk_ += fs.id_unknown;
  idbad_ += fs.id_wrong;
  return fs;
}

void Scorer::add_missing_frame(const Truth& truth) {
  const int n = static_cast<int>(truth.robots.size());
  fn_ += n;
  ++frames_;
  per_p_.push_back(1.0);
  per_r_.push_back(n ? 0.0 : 1.0);
}

Summary Scorer::summary() const {
  Summary s;
  s.frames = frames_;
  s.precision = 100.0 * mean_or_zero(per_p_);
  s.recall = 100.0 * mean_or_zero(per_r_);
  s.pooled_precision = 100.0 * tp_ / std::max(1, tp_ + fp_);
  s.pooled_recall = 100.0 * tp_ / std::max(1, tp_ + fn_);
  s.id_accuracy = 100.0 * idok_ / std::max(1, tp_);
  s.id_unknown = 100.0 * idunk_ / std::max(1, tp_);
  s.id_wrong = 100.0 * idbad_ / std::max(1, tp_);
  s.pos_rms_px = std::sqrt(mean_or_zero(pos2_));
  if (!head2_.empty()) s.heading_rms_deg = std::sqrt(mean_or_zero(head2_)) * 180.0 / M_PI;
  s.tp = tp_;
  s.fp = fp_;
  s.fn = fn_;
  return s;
}

}  // namespace mrt::tools
