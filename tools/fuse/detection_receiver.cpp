#include "detection_receiver.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "ssl_vision.pb-c.h"

namespace mrt::fuse {
namespace {

bool add_robots(SSLDetectionRobot* const* robots, size_t n, mrt_color color, CameraFrame& out,
                std::string& error) {
  for (size_t i = 0; i < n; ++i) {
    const SSLDetectionRobot& r = *robots[i];
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || std::fabs(r.x) > 1e7 || std::fabs(r.y) > 1e7) {
      error = "a robot position that is not a finite field position";
      return false;
    }
    mrt_pose p{};
    p.x = r.x;
    p.y = r.y;
    p.heading = r.has_orientation && std::isfinite(r.orientation) ? r.orientation : NAN;
    const int base = color == MRT_COLOR_BLUE ? 64 : 0;
    p.id = r.has_robot_id && r.robot_id < 64 ? base + static_cast<int>(r.robot_id) : MRT_ID_UNKNOWN;
    p.color = color;
    p.confidence = std::isfinite(r.confidence) ? std::fmin(1.0f, std::fmax(0.0f, r.confidence)) : 0;
    p.radius = NAN;
    out.robots.push_back(p);
  }
  return true;
}

}  // namespace

std::optional<CameraFrame> decode_detection(const uint8_t* data, size_t size, std::string& error) {
  error.clear();
  SSLWrapperPacket* w = ssl__wrapper_packet__unpack(nullptr, size, data);
  if (!w) {
    error = "not an SSL_WrapperPacket (" + std::to_string(size) + " bytes)";
    return std::nullopt;
  }
  std::optional<CameraFrame> out;
  if (w->detection) {
    const SSLDetectionFrame& d = *w->detection;
    CameraFrame f;
    f.camera_id = d.camera_id;
    f.frame_number = d.frame_number;
    f.t_capture = d.t_capture;
    if (!std::isfinite(f.t_capture)) {
      error = "t_capture is not finite";
    } else if (add_robots(d.robots_yellow, d.n_robots_yellow, MRT_COLOR_RED, f, error) &&
               add_robots(d.robots_blue, d.n_robots_blue, MRT_COLOR_BLUE, f, error)) {
      out = std::move(f);
    }
  }
  ssl__wrapper_packet__free_unpacked(w, nullptr);
  return out;
}

DetectionReceiver::~DetectionReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

bool DetectionReceiver::open(const publish::PublishTarget& listen, const std::string& interface_addr,
                             std::string& error) {
  in_addr group{}, iface{};
  if (::inet_pton(AF_INET, listen.address.c_str(), &group) != 1) {
    error = "listen address '" + listen.address + "' is not an IPv4 address";
    return false;
  }
  iface.s_addr = htonl(INADDR_ANY);
  if (!interface_addr.empty() && ::inet_pton(AF_INET, interface_addr.c_str(), &iface) != 1) {
    error = "interface address '" + interface_addr + "' is not an IPv4 address";
    return false;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = std::string("cannot create a UDP socket: ") + std::strerror(errno);
    return false;
  }
  const int one = 1;
  // Several listeners of one group on a host (SSL clients and mrt-fuse).
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  // Detection packets of 16 cameras at 60+ fps: room for bursts.
  const int rcvbuf = 4 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  const bool multicast = IN_MULTICAST(ntohl(group.s_addr));
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(listen.port);
  // A group is received on the group's address; a unicast one on itself.
  sa.sin_addr = group;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    error = "cannot listen on " + listen.address + ":" + std::to_string(listen.port) + ": " + std::strerror(errno);
    return false;
  }
  if (multicast) {
    ip_mreq mreq{};
    mreq.imr_multiaddr = group;
    mreq.imr_interface = iface;
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
      error = "cannot join multicast group " + listen.address + ": " + std::strerror(errno);
      return false;
    }
  }
  socklen_t n = sizeof sa;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &n);
  port_ = ntohs(sa.sin_port);
  return true;
}

bool DetectionReceiver::receive(std::vector<uint8_t>& bytes, double timeout_s, std::string& error) {
  bytes.clear();
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(std::fmax(0.0, timeout_s) * 1000));
  const int r = ::poll(&p, 1, ms);
  if (r < 0) {
    if (errno == EINTR) return false;
    error = std::string("poll: ") + std::strerror(errno);
    return false;
  }
  if (r == 0) return false;
  bytes.resize(65536);
  const ssize_t got = ::recv(fd_, bytes.data(), bytes.size(), 0);
  if (got < 0) {
    bytes.clear();
    if (errno == EINTR || errno == EAGAIN) return false;
    error = std::string("recv: ") + std::strerror(errno);
    return false;
  }
  bytes.resize(static_cast<size_t>(got));
  return true;
}

}  // namespace mrt::fuse
