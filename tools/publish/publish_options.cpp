#include "publish_options.hpp"

#include "strict_number.hpp"

namespace mrt::publish {

bool is_publish_option(const std::string& name) {
  return name == "--publish" || name == "--publish-scale" || name == "--publish-origin" ||
         name == "--publish-camera-id" || name == "--publish-tracked";
}

std::string apply_publish_option(const std::string& name, const std::string& value,
                                 PublishOptions& out) {
  std::string error;
  if (name == "--publish") {
    PublishTarget t;
    if (!parse_publish_target(value, t, error)) return error;
    out.target = t;
    return "";
  }
  if (name == "--publish-tracked") {
    PublishTarget t;
    t.port = kTrackedPort;
    if (!parse_publish_target(value, t, error, kTrackedPort)) return error;
    out.tracked_target = t;
    return "";
  }
  if (name == "--publish-scale") {
    double s;
    if (!mrt::tools::parse_float(value, 1e-6, 1e6, s) || !(s > 0))
      return "expects millimetres per pixel (> 0)";
    out.mapping.mm_per_px = s;
    return "";
  }
  if (name == "--publish-origin") {
    if (!parse_origin(value, out.mapping, error)) return error;
    out.origin_given = true;
    return "";
  }
  if (name == "--publish-camera-id") {
    long id;
    if (!mrt::tools::parse_int(value, 0, 1000000, id)) return "expects a number in 0..1000000";
    out.camera_id = static_cast<unsigned>(id);
    return "";
  }
  return "not a publish option";
}

std::string publish_help_text() {
  return "  --publish ADDR:PORT   send each frame's robots as SSL-Vision packets\n"
         "                        (SSL_WrapperPacket, proto2) to ADDR:PORT; ADDR alone\n"
         "                        means port 10006, :PORT the group 224.5.23.2\n"
         "                        [224.5.23.2:10006 is SSL-Vision's own]\n"
         "  --publish-scale S     uncalibrated: field millimetres per arena pixel [1]\n"
         "  --publish-origin X,Y  uncalibrated: arena pixel at field (0, 0); field y\n"
         "                        points up the image, orientation = -heading [the arena\n"
         "                        centre]. A calibrated rig's poses (--calibration) are\n"
         "                        sent at their field poses, per camera, and these two\n"
         "                        are not used\n"
         "  --publish-camera-id N uncalibrated: camera_id of the packets [0]\n"
         "  --publish-tracked ADDR:PORT  (with --track) send the tracks as SSL tracked\n"
         "                        packets (TrackerWrapperPacket: metres, m/s) [ADDR alone\n"
         "                        means port 10010, :PORT the group 224.5.23.2]\n"
         "                        Red rings are sent as robots_yellow, blue rings as\n"
         "                        robots_blue, robot_id = marker ID mod 64.\n";
}

const std::vector<std::string>& publish_option_names() {
  static const std::vector<std::string> names = {"--publish", "--publish-scale", "--publish-origin",
                                                 "--publish-camera-id", "--publish-tracked"};
  return names;
}

}  // namespace mrt::publish
