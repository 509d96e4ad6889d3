#include "tracked_packet.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "ssl_tracked.pb-c.h"

namespace mrt::publish {

std::string random_uuid() {
  std::random_device rd;
  uint8_t b[16];
  for (auto &x : b) x = static_cast<uint8_t>(rd());
  b[6] = static_cast<uint8_t>((b[6] & 0x0f) | 0x40);  // version 4
  b[8] = static_cast<uint8_t>((b[8] & 0x3f) | 0x80);  // RFC 4122 variant
  char s[37];
  std::snprintf(s, sizeof s, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1],
                b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14], b[15]);
  return s;
}

std::vector<uint8_t> encode_tracker_packet(const TrackedFrameOut &frame, const FieldMapping &map,
                                           const std::string &uuid) {
  const double m_per_px = map.mm_per_px * 1e-3;
  const size_t n = frame.tracks.size();
  std::vector<TrackedRobot> robots(n);
  std::vector<RobotId> ids(n);
  std::vector<Vector2> pos(n), vel(n);
  std::vector<TrackedRobot *> sent;
  for (size_t i = 0; i < n; ++i) {
    const mrt_track &t = frame.tracks[i];
    if (t.id < 0 || std::isnan(t.heading)) continue;
    robot_id__init(&ids[i]);
    ids[i].id = static_cast<uint32_t>(t.id % 64);
    ids[i].team_color = t.color == MRT_COLOR_BLUE ? TEAM_COLOR__TEAM_COLOR_BLUE : TEAM_COLOR__TEAM_COLOR_YELLOW;
    vector2__init(&pos[i]);
    pos[i].x = static_cast<float>((t.x - map.origin_x) * m_per_px);
    pos[i].y = static_cast<float>(map.y_sign() * (t.y - map.origin_y) * m_per_px);
    vector2__init(&vel[i]);
    vel[i].x = static_cast<float>(t.vx * m_per_px);
    vel[i].y = static_cast<float>(map.y_sign() * t.vy * m_per_px);
    TrackedRobot &r = robots[i];
    tracked_robot__init(&r);
    r.robot_id = &ids[i];
    r.pos = &pos[i];
    r.orientation = static_cast<float>(map.y_sign() * t.heading);  // image y down: angles change sign
    r.vel = &vel[i];
    r.has_vel_angular = 1;
    r.vel_angular = static_cast<float>(map.y_sign() * t.omega);
    r.has_visibility = 1;
    r.visibility = t.visibility;
    sent.push_back(&r);
  }
  TrackedFrame tf;
  tracked_frame__init(&tf);
  tf.frame_number = frame.frame_number;
  tf.timestamp = frame.timestamp;
  tf.n_robots = sent.size();
  tf.robots = sent.data();
  TrackerWrapperPacket w;
  tracker_wrapper_packet__init(&w);
  std::string id = uuid, source = "mrt";
  w.uuid = id.data();
  w.source_name = source.data();
  w.tracked_frame = &tf;
  std::vector<uint8_t> bytes(tracker_wrapper_packet__get_packed_size(&w));
  tracker_wrapper_packet__pack(&w, bytes.data());
  return bytes;
}

}  // namespace mrt::publish
