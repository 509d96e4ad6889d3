#include "detection_sender.hpp"

#include "geometry_packet.hpp"

namespace mrt::publish {

bool DetectionSender::send(DetectionFrame frame, const FieldMapping& map, std::string& error) {
  if (!rig_) return pub_.send(frame, map, error);
  bool ok = true;
  std::string why;
  auto note = [&](bool sent) {
    if (!sent && ok) {
      ok = false;
      error = why;
    }
  };
  const auto now = std::chrono::steady_clock::now();
  if (!geometry_sent_ || now - geometry_at_ >= std::chrono::seconds(1)) {
    note(pub_.send_bytes(encode_geometry_packet(*rig_, field_size_seen(*rig_)), "geometry", why));
    geometry_sent_ = true;
    geometry_at_ = now;
  }
  const std::vector<mrt_pose> poses = std::move(frame.robots);
  for (const auto& cam : rig_->cameras) {
    frame.camera_id = static_cast<uint32_t>(cam.id);
    frame.robots.clear();
    for (const mrt_pose& p : poses)
      if (p.camera == cam.id) frame.robots.push_back(p);
    note(pub_.send(frame, map, why));
  }
  return ok;
}

}  // namespace mrt::publish
