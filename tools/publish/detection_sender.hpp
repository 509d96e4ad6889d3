// One frame's robots as SSL-Vision sends them, for mrt-replay and mrt-live:
// one detection packet for an uncalibrated arena (its pixels mapped by
// FieldMapping), or, with a rig calibration, one packet per camera (each
// robot in the packet of the camera it is reported from, at its field pose,
// so a client that does not fuse sees each robot once) and the rig's
// geometry packet first and then once a second (issue 12).
#pragma once

#include <chrono>
#include <string>

#include "rig_file.hpp"
#include "ssl_publisher.hpp"

namespace mrt::publish {

class DetectionSender {
 public:
  // rig: null for an uncalibrated arena; else it must outlive the sender.
  DetectionSender(SslPublisher& publisher, const tools::RigCalibration* rig) : pub_(publisher), rig_(rig) {}

  // frame.robots are the frame's poses; frame.camera_id is used only
  // without a rig. Every packet is tried; false (with the first failure's
  // `error`) when any failed: a busy network must not stop tracking.
  bool send(DetectionFrame frame, const FieldMapping& map, std::string& error);

 private:
  SslPublisher& pub_;
  const tools::RigCalibration* rig_;
  bool geometry_sent_ = false;
  std::chrono::steady_clock::time_point geometry_at_{};
};

}  // namespace mrt::publish
