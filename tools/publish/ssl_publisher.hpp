// Detections as SSL-Vision packets over UDP (multicast or unicast), so that
// RoboCup SSL clients read mrt's poses as if SSL-Vision had sent them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace mrt::publish {

// Image pixels -> SSL field millimetres. SSL's y axis points up while the
// image's points down, so y and the heading change sign. Positions that are
// field millimetres already (y up: a calibrated tracker's, or mrt-fuse's
// tracks of SSL detections) take field_units(): no scale, no sign change.
struct FieldMapping {
  double mm_per_px = 1.0;
  double origin_x = 1024, origin_y = 1024;  // the pixel that is field (0, 0)
  bool y_up = false;  // positions are in the field frame: y is not flipped
  // -1 for image pixels (y down), +1 for field units: multiplies y, vy,
  // heading and angular velocity.
  double y_sign() const { return y_up ? 1.0 : -1.0; }
  static FieldMapping field_units() { return FieldMapping{1.0, 0.0, 0.0, true}; }
};

struct PublishTarget {
  std::string address = "224.5.23.2";  // SSL-Vision's detection group
  uint16_t port = 10006;
};

// "ADDR:PORT", "ADDR" (port default_port) or ":PORT" (address 224.5.23.2).
bool parse_publish_target(const std::string& text, PublishTarget& out, std::string& error,
                          uint16_t default_port = 10006);
// The SSL tracked format's port (TrackerWrapperPacket, 224.5.23.2:10010).
constexpr uint16_t kTrackedPort = 10010;
// "X,Y" in pixels.
// Each coordinate of --publish-origin within +-kPublishOriginLimitPx (the check and the help's range).
constexpr double kPublishOriginLimitPx = 1e6;
bool parse_origin(const std::string& text, FieldMapping& out, std::string& error);

struct DetectionFrame {
  uint32_t frame_number = 0;
  double t_capture = 0;         // seconds, host clock (what clients compare with t_sent)
  double t_capture_camera = -1; // seconds, camera clock; < 0: not sent
  uint32_t camera_id = 0;
  std::vector<mrt_pose> robots;
};

// The serialised SSL_WrapperPacket. Red rings go to robots_yellow and blue
// rings to robots_blue, robot_id = id mod 64 (the marker's barcode). A pose
// from a calibrated rig (camera_mask set, field pose set) is sent at its field
// pose, not through `map`; others through `map`. A NaN heading is sent
// without orientation (the field is optional).
std::vector<uint8_t> encode_wrapper_packet(const DetectionFrame& frame, const FieldMapping& map,
                                           double t_sent);

class SslPublisher {
 public:
  SslPublisher() = default;
  SslPublisher(const SslPublisher&) = delete;
  SslPublisher& operator=(const SslPublisher&) = delete;
  ~SslPublisher();

  // Multicast targets get TTL 1 (the lab's segment) and loopback on, so a
  // client on the same machine hears them too.
  bool open(const PublishTarget& target, std::string& error);
  // A send failure is returned, not fatal: a busy network must not stop tracking.
  bool send(const DetectionFrame& frame, const FieldMapping& map, std::string& error);
  // Any serialised packet (the tracked format's too), with the same limits.
  bool send_bytes(const std::vector<uint8_t>& bytes, const std::string& what, std::string& error);
  uint64_t packets_sent() const { return sent_; }

 private:
  int fd_ = -1;
  std::vector<uint8_t> addr_;  // sockaddr_in
  uint64_t sent_ = 0;
};

}  // namespace mrt::publish
