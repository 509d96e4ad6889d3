#include "detection_stream.hpp"

#include <cmath>

namespace mrt::track::testing {

int robot_id(int index, const StreamFaults &faults) {
  const int id = index % faults.ids;
  return (index / faults.ids) % 2 ? id + 64 : id;
}

bool DetectionStream::hidden(int index, double t) const {
  return index == faults_.hidden_robot && t >= faults_.hidden_from_s &&
         t < faults_.hidden_from_s + faults_.hidden_for_s;
}

std::vector<mrt_pose> DetectionStream::detect(const std::vector<RobotTruth> &truth, double t,
                                              std::vector<double> &errors) {
  std::normal_distribution<double> position(0, faults_.position_noise_px), heading(0, faults_.heading_noise_rad);
  std::uniform_real_distribution<double> chance(0, 1), confidence(0.5, 1.0);
  std::uniform_int_distribution<int> other_id(1, faults_.ids - 1);
  std::vector<mrt_pose> poses;
  detected_.assign(truth.size(), false);
  for (const RobotTruth &r : truth) {
    if (hidden(r.index, t) || chance(rng_) < faults_.dropped) continue;
    detected_[size_t(&r - truth.data())] = true;
    mrt_pose p{};
    const double ex = position(rng_), ey = position(rng_);
    p.x = float(r.x + ex);
    p.y = float(r.y + ey);
    errors.push_back(std::hypot(double(p.x) - r.x, double(p.y) - r.y));
    p.heading = chance(rng_) < faults_.no_heading ? NAN : float(std::remainder(r.heading + heading(rng_), 2 * M_PI));
    const int id = robot_id(r.index, faults_);
    p.color = id >= 64 ? MRT_COLOR_BLUE : MRT_COLOR_RED;
    const double misread = chance(rng_);
    if (misread < faults_.wrong_id)
      p.id = (id % 64 + other_id(rng_)) % faults_.ids + (id >= 64 ? 64 : 0);  // another ID of its colour
    else if (misread < faults_.wrong_id + faults_.unknown_id)
      p.id = MRT_ID_UNKNOWN;
    else
      p.id = id;
    p.confidence = float(confidence(rng_));
    p.radius = 13;
    poses.push_back(p);
  }
  return poses;
}

}  // namespace mrt::track::testing
