// SSL-Vision packets decoded by protoc (--decode), independently of the
// protobuf-c code that wrote them, and read back from protoc's text form.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace live_test {

struct SslRobot {
  std::string team;  // "robots_yellow" or "robots_blue"
  double confidence = -1, x = 0, y = 0, orientation = 0, pixel_x = 0, pixel_y = 0;
  int robot_id = -1;
  bool has_robot_id = false, has_orientation = false;  // the optional fields protoc printed
};

struct SslFrame {
  uint32_t frame_number = 0;
  double t_capture = 0, t_sent = 0;
  int camera_id = -1;
  std::vector<SslRobot> robots;  // in the order protoc printed them
};

// Runs $MRT_PROTOC --decode=SSL_WrapperPacket on the bytes (written to
// scratch_path first) with $MRT_SSL_PROTO; throws on a failure of protoc.
SslFrame decode_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch_path);

// Runs $MRT_PROTOC --decode=SSL_WrapperPacket and returns protoc's text form
// (for the geometry packets); throws on a failure of protoc.
std::string decode_wrapper_text_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch_path);

// Runs $MRT_PROTOC --decode=TrackerWrapperPacket with $MRT_SSL_TRACKED_PROTO
// and returns protoc's text form; throws on a failure of protoc.
std::string decode_tracked_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch_path);

}  // namespace live_test
