// SSL-Vision detection packets in: a UDP socket on a multicast group (or a
// unicast address) and the decoding of each SSL_WrapperPacket's detection
// frame into field-frame robots, for mrt-fuse.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "ssl_publisher.hpp"

namespace mrt::fuse {

// One camera's detection frame, robots in the field frame: x, y in mm,
// heading = SSL orientation (rad, CCW from +x), id 0..63 yellow (red rings)
// and 64..127 blue, as mrt numbers them.
struct CameraFrame {
  uint32_t camera_id = 0;
  uint32_t frame_number = 0;
  double t_capture = 0;  // s, the sender's clock
  std::vector<mrt_pose> robots;
};

// Decodes one datagram. nullopt (with why) for a packet that is not an
// SSL_WrapperPacket; a wrapper without a detection frame (geometry only)
// gives nullopt with `error` empty.
std::optional<CameraFrame> decode_detection(const uint8_t* data, size_t size, std::string& error);

class DetectionReceiver {
 public:
  DetectionReceiver() = default;
  DetectionReceiver(const DetectionReceiver&) = delete;
  DetectionReceiver& operator=(const DetectionReceiver&) = delete;
  ~DetectionReceiver();

  // Binds ADDR:PORT; a multicast ADDR is joined on every interface (the
  // address `interface_addr`, default any).
  bool open(const publish::PublishTarget& listen, const std::string& interface_addr, std::string& error);
  // Waits up to timeout_s for a datagram; false on a timeout (`bytes` empty)
  // or an error (`error` set).
  bool receive(std::vector<uint8_t>& bytes, double timeout_s, std::string& error);
  uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

}  // namespace mrt::fuse
