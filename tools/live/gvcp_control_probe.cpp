#include "gvcp_control_probe.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

namespace mrt::live {
namespace {

// GigE Vision 2.0, GVCP: port 3956, READREG_CMD 0x0080 / READREG_ACK 0x0081,
// the CCP register at 0x0A00 (bit 0 exclusive, bit 1 control access).
constexpr uint16_t kGvcpPort = 3956;
constexpr uint16_t kReadRegCmd = 0x0080, kReadRegAck = 0x0081;
constexpr uint32_t kCcpAddress = 0x0A00;
constexpr uint16_t kRequestId = 0x4d52;  // any nonzero ID; the answer echoes it

}  // namespace

ControlState probe_control(const std::string& address, int timeout_ms) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(kGvcpPort);
  if (::inet_pton(AF_INET, address.c_str(), &to.sin_addr) != 1) return ControlState::kNoAnswer;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return ControlState::kNoAnswer;
  // Header: 0x42, flags (0x01: acknowledge), command, payload length, request ID.
  uint8_t cmd[12] = {0x42, 0x01, kReadRegCmd >> 8, kReadRegCmd & 0xff, 0, 4,
                     kRequestId >> 8, kRequestId & 0xff,
                     static_cast<uint8_t>(kCcpAddress >> 24), static_cast<uint8_t>(kCcpAddress >> 16),
                     static_cast<uint8_t>(kCcpAddress >> 8), static_cast<uint8_t>(kCcpAddress)};
  ControlState state = ControlState::kNoAnswer;
  if (::sendto(fd, cmd, sizeof cmd, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) ==
      static_cast<ssize_t>(sizeof cmd)) {
    pollfd p{fd, POLLIN, 0};
    uint8_t ack[64];
    while (::poll(&p, 1, timeout_ms) == 1) {
      const ssize_t n = ::recv(fd, ack, sizeof ack, 0);
      // Status (2), answer (2), length (2), ID (2), then the register value.
      if (n < 12 || ((ack[2] << 8) | ack[3]) != kReadRegAck ||
          ((ack[6] << 8) | ack[7]) != kRequestId)
        continue;
      if (((ack[0] << 8) | ack[1]) != 0) break;  // an error status: no answer to trust
      const uint32_t ccp = (static_cast<uint32_t>(ack[8]) << 24) | (ack[9] << 16) | (ack[10] << 8) | ack[11];
      state = (ccp & 0x3) ? ControlState::kHeld : ControlState::kFree;
      break;
    }
  }
  ::close(fd);
  return state;
}

}  // namespace mrt::live
