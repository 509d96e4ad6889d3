#include "ssl_text.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "live_test_util.hpp"

namespace live_test {

namespace {

// protoc --decode=MESSAGE of one packet, with the .proto that $PROTO_ENV
// names: the independent decoder both packet kinds are checked with.
std::string protoc_decode(const std::vector<uint8_t>& packet, const std::string& scratch, const char* message,
                          const char* proto_env) {
  {
    std::ofstream out(scratch, std::ios::binary);
    out.write(reinterpret_cast<const char*>(packet.data()), static_cast<std::streamsize>(packet.size()));
  }
  const std::filesystem::path proto = env_or_die(proto_env);
  const std::string cmd = "'" + env_or_die("MRT_PROTOC") + "' --decode=" + message + " --proto_path='" +
                          proto.parent_path().string() + "' '" + proto.filename().string() + "' < '" + scratch +
                          "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string text;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  if (::pclose(p) != 0) throw std::runtime_error("protoc failed on the packet: " + cmd);
  return text;
}

}  // namespace

SslFrame decode_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch) {
  const std::string text = protoc_decode(packet, scratch, "SSL_WrapperPacket", "MRT_SSL_PROTO");

  SslFrame f;
  std::istringstream in(text);
  SslRobot* robot = nullptr;
  for (std::string line; std::getline(in, line);) {
    const size_t b = line.find_first_not_of(' ');
    if (b == std::string::npos) continue;
    line = line.substr(b);
    if (line == "robots_yellow {" || line == "robots_blue {") {
      f.robots.push_back({});
      robot = &f.robots.back();
      robot->team = line.substr(0, line.size() - 2);
      continue;
    }
    if (line == "}") {
      robot = nullptr;
      continue;
    }
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon);
    const double v = std::stod(line.substr(colon + 2));
    if (robot) {
      if (key == "confidence") robot->confidence = v;
      else if (key == "robot_id") {
        robot->robot_id = static_cast<int>(v);
        robot->has_robot_id = true;
      }
      else if (key == "x") robot->x = v;
      else if (key == "y") robot->y = v;
      else if (key == "orientation") {
        robot->orientation = v;
        robot->has_orientation = true;
      }
      else if (key == "pixel_x") robot->pixel_x = v;
      else if (key == "pixel_y") robot->pixel_y = v;
    } else if (key == "frame_number") {
      f.frame_number = static_cast<uint32_t>(v);
    } else if (key == "t_capture") {
      f.t_capture = v;
    } else if (key == "t_sent") {
      f.t_sent = v;
    } else if (key == "camera_id") {
      f.camera_id = static_cast<int>(v);
    }
  }
  return f;
}

std::string decode_wrapper_text_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch) {
  return protoc_decode(packet, scratch, "SSL_WrapperPacket", "MRT_SSL_PROTO");
}

std::string decode_tracked_with_protoc(const std::vector<uint8_t>& packet, const std::string& scratch) {
  return protoc_decode(packet, scratch, "TrackerWrapperPacket", "MRT_SSL_TRACKED_PROTO");
}

}  // namespace live_test
