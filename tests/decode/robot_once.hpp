// The decode tests' check that each truth robot is reported once, at its
// pose: against the truth, not against another run's output.
#pragma once

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "test_support.hpp"

namespace mrt_test {

// Each truth robot is reported exactly once: one pose of its ID, within
// max_pos px and max_head_deg of it, and no pose of an ID the truth lacks.
// The truth's IDs must be distinct. Poses need id, x, y, heading.
template <typename Pose>
void check_each_robot_once(const std::vector<TruthRobot>& truth, const std::vector<Pose>& poses, double max_pos,
                           double max_head_deg) {
  for (size_t i = 0; i < truth.size(); ++i)
    for (size_t j = i + 1; j < truth.size(); ++j) REQUIRE(truth[i].id != truth[j].id);
  for (const auto& t : truth) {
    int same_id = 0;
    for (const auto& p : poses) {
      if (p.id != t.id) continue;
      ++same_id;
      INFO("robot " << t.id << " at (" << t.x << ", " << t.y << ", " << t.heading << ") reported at (" << p.x
                    << ", " << p.y << ", " << p.heading << ")");
      CHECK(std::hypot(p.x - t.x, p.y - t.y) <= max_pos);
      CHECK(std::abs(wrap_angle(p.heading - t.heading)) * 180 / M_PI <= max_head_deg);
    }
    INFO("robot " << t.id << " at (" << t.x << ", " << t.y << ")");
    CHECK(same_id == 1);
  }
  for (const auto& p : poses) {
    bool known = false;
    for (const auto& t : truth) known |= t.id == p.id;
    INFO("pose of id " << p.id << " at (" << p.x << ", " << p.y << ")");
    CHECK(known);
  }
}

}  // namespace mrt_test
