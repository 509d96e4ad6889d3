#include "ssl_publisher.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include "ssl_vision.pb-c.h"
#include "strict_number.hpp"

namespace mrt::publish {

bool parse_publish_target(const std::string& text, PublishTarget& out, std::string& error,
                          uint16_t default_port) {
  PublishTarget t;
  t.port = default_port;
  std::string addr = text, port;
  if (size_t colon = text.rfind(':'); colon != std::string::npos) {
    addr = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  if (!addr.empty()) t.address = addr;
  in_addr probe{};
  if (::inet_pton(AF_INET, t.address.c_str(), &probe) != 1) {
    error = "expects an IPv4 address, ADDR:PORT or :PORT";
    return false;
  }
  if (!port.empty() || text.find(':') != std::string::npos) {
    long p;
    if (!mrt::tools::parse_int(port, 1, 65535, p)) {
      error = "expects a port in 1..65535";
      return false;
    }
    t.port = static_cast<uint16_t>(p);
  }
  out = t;
  return true;
}

bool parse_origin(const std::string& text, FieldMapping& out, std::string& error) {
  const size_t comma = text.find(',');
  double x, y;
  if (comma == std::string::npos ||
      !mrt::tools::parse_float(text.substr(0, comma), -kPublishOriginLimitPx, kPublishOriginLimitPx, x) ||
      !mrt::tools::parse_float(text.substr(comma + 1), -kPublishOriginLimitPx, kPublishOriginLimitPx, y)) {
    error = "expects X,Y in pixels";
    return false;
  }
  out.origin_x = x;
  out.origin_y = y;
  return true;
}

std::vector<uint8_t> encode_wrapper_packet(const DetectionFrame& frame, const FieldMapping& map,
                                           double t_sent) {
  std::vector<SSLDetectionRobot> robots(frame.robots.size());
  std::vector<SSLDetectionRobot*> yellow, blue;
  for (size_t i = 0; i < frame.robots.size(); ++i) {
    const mrt_pose& p = frame.robots[i];
    SSLDetectionRobot& r = robots[i];
    ssl__detection_robot__init(&r);
    r.confidence = p.confidence;
    // An unknown ID is left out (robot_id is optional in SSL-Vision's
    // proto), as an unknown heading is: -1 % 64 would go out as 4294967295.
    r.has_robot_id = p.id >= 0 ? 1 : 0;
    r.robot_id = p.id >= 0 ? static_cast<uint32_t>(p.id % 64) : 0;
    // A calibrated rig's pose carries its field pose (mm, y up): that is what
    // SSL wants, whatever the mapping; pixel_x/pixel_y stay its camera's.
    const bool calibrated = p.camera_mask != 0 && std::isfinite(p.field_x) && std::isfinite(p.field_y);
    if (calibrated) {
      r.x = p.field_x;
      r.y = p.field_y;
    } else {
      r.x = static_cast<float>((p.x - map.origin_x) * map.mm_per_px);
      r.y = static_cast<float>(map.y_sign() * (p.y - map.origin_y) * map.mm_per_px);
    }
    const float heading = calibrated ? p.field_heading : static_cast<float>(map.y_sign() * p.heading);
    r.has_orientation = std::isfinite(heading) ? 1 : 0;
    r.orientation = std::isfinite(heading) ? heading : 0;
    r.pixel_x = p.x;
    r.pixel_y = p.y;
    (p.color == MRT_COLOR_BLUE ? blue : yellow).push_back(&r);
  }
  SSLDetectionFrame det;
  ssl__detection_frame__init(&det);
  det.frame_number = frame.frame_number;
  det.t_capture = frame.t_capture;
  det.t_sent = t_sent;
  if (frame.t_capture_camera >= 0) {
    det.has_t_capture_camera = 1;
    det.t_capture_camera = frame.t_capture_camera;
  }
  det.camera_id = frame.camera_id;
  det.n_robots_yellow = yellow.size();
  det.robots_yellow = yellow.data();
  det.n_robots_blue = blue.size();
  det.robots_blue = blue.data();
  SSLWrapperPacket wrapper;
  ssl__wrapper_packet__init(&wrapper);
  wrapper.detection = &det;
  std::vector<uint8_t> bytes(ssl__wrapper_packet__get_packed_size(&wrapper));
  ssl__wrapper_packet__pack(&wrapper, bytes.data());
  return bytes;
}

SslPublisher::~SslPublisher() {
  if (fd_ >= 0) ::close(fd_);
}

bool SslPublisher::open(const PublishTarget& target, std::string& error) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(target.port);
  if (::inet_pton(AF_INET, target.address.c_str(), &sa.sin_addr) != 1) {
    error = "publish address '" + target.address + "' is not an IPv4 address";
    return false;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = std::string("cannot create a UDP socket: ") + std::strerror(errno);
    return false;
  }
  if (IN_MULTICAST(ntohl(sa.sin_addr.s_addr))) {
    const unsigned char ttl = 1, loop = 1;
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  }
  addr_.assign(reinterpret_cast<const uint8_t*>(&sa), reinterpret_cast<const uint8_t*>(&sa) + sizeof sa);
  return true;
}

bool SslPublisher::send(const DetectionFrame& frame, const FieldMapping& map, std::string& error) {
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  const double t_sent = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
  return send_bytes(encode_wrapper_packet(frame, map, t_sent), "frame " + std::to_string(frame.frame_number),
                    error);
}

bool SslPublisher::send_bytes(const std::vector<uint8_t>& bytes, const std::string& what, std::string& error) {
  // 65507 bytes is the most one UDP datagram holds (about 2000 robots).
  if (bytes.size() > 65507) {
    error = what + ": packet of " + std::to_string(bytes.size()) + " bytes exceeds one UDP datagram, not sent";
    return false;
  }
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                             reinterpret_cast<const sockaddr*>(addr_.data()),
                             static_cast<socklen_t>(addr_.size()));
  if (n != static_cast<ssize_t>(bytes.size())) {
    error = std::string("publish: send failed: ") + std::strerror(errno);
    return false;
  }
  ++sent_;
  return true;
}

}  // namespace mrt::publish
