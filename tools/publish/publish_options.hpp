// The --publish* options, shared by mrt-live and mrt-publish so that both
// spell and check them the same way.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "option_help.hpp"
#include "ssl_publisher.hpp"

namespace mrt::publish {

struct PublishOptions {
  std::optional<PublishTarget> target;  // set by --publish
  std::optional<PublishTarget> tracked_target;  // set by --publish-tracked (TrackerWrapperPacket)
  FieldMapping mapping;
  bool origin_given = false;  // else the tool puts field (0, 0) at the arena centre
  unsigned camera_id = 0;
};

// --publish-scale's millimetres per pixel and --publish-camera-id's range,
// for the check and the help alike.
constexpr double kPublishScaleMin = 1e-6, kPublishScaleMax = 1e6;
constexpr long kPublishCameraIdMax = 1000000;

// true if `name` is one of the --publish* options (all take a value).
bool is_publish_option(const std::string& name);
// "" when the value is fine, else why not.
std::string apply_publish_option(const std::string& name, const std::string& value,
                                 PublishOptions& out);

// Help lines for the options, indented like the tools' other options (the
// help of publish_option_rows).
std::string publish_help_text();

// What a tool publishes: mrt-live and mrt-replay the detections and, with
// --track, the tracks; mrt-publish re-sends detections it reads and has no
// tracks, so its --publish-tracked is refused (saying where tracks come
// from) and left out of its help rather than taken and ignored.
enum class PublishedKinds { kDetectionsAndTracks, kDetectionsOnly };

// The --publish* options as rows of a table-driven tool whose options hold
// a PublishOptions at `field`: each row checks through apply_publish_option.
template <class Options>
std::vector<tools::OptionRow<Options>> publish_option_rows(
    PublishOptions Options::*field, PublishedKinds kinds = PublishedKinds::kDetectionsAndTracks) {
  auto spec = [field](const char* name) {
    return tools::OptionSpec<Options>{true, [field, name](const std::string& v, Options& o) {
                                        return apply_publish_option(name, v, o.*field);
                                      }};
  };
  using tools::option_row;
  const auto tracked = [&]() -> tools::OptionRow<Options> {
    if (kinds == PublishedKinds::kDetectionsOnly)
      return option_row<Options>(
          {"--publish-tracked"}, "ADDR:PORT", "",
          tools::OptionSpec<Options>{true, [](const std::string&, Options&) -> std::string {
                                       return "not in mrt-publish, which sends the detections it reads: tracks go "
                                              "out from mrt-replay or mrt-live with --track --publish-tracked";
                                     }});
    return option_row<Options>({"--publish-tracked"}, "ADDR:PORT",
                               "(with --track) send the tracks as SSL tracked packets (TrackerWrapperPacket: "
                               "metres, m/s) [ADDR alone means port 10010, :PORT the group 224.5.23.2]",
                               spec("--publish-tracked"));
  };
  const std::string scale_range = tools::range_text(kPublishScaleMin, kPublishScaleMax);
  const std::string id_range = tools::range_text(0, static_cast<double>(kPublishCameraIdMax));
  return {
      option_row<Options>({"--publish"}, "ADDR:PORT",
                          "send each frame's robots as SSL-Vision packets (SSL_WrapperPacket, proto2) to "
                          "ADDR:PORT; ADDR alone means port 10006, :PORT the group 224.5.23.2 "
                          "[224.5.23.2:10006 is SSL-Vision's own]",
                          spec("--publish")),
      option_row<Options>({"--publish-scale"}, "S",
                          "uncalibrated: field millimetres per arena pixel, " + scale_range + " [1]",
                          spec("--publish-scale")),
      option_row<Options>({"--publish-origin"}, "X,Y",
                          "uncalibrated: arena pixel at field (0, 0), each in " +
                              tools::range_text(-kPublishOriginLimitPx, kPublishOriginLimitPx) +
                              "; field y points up the image, "
                          "orientation = -heading [the arena centre]. A calibrated rig's poses "
                          "(--calibration) are sent at their field poses, per camera, and these two are "
                          "not used",
                          spec("--publish-origin")),
      option_row<Options>({"--publish-camera-id"}, "N",
                          "uncalibrated: camera_id of the packets, " + id_range + " [0]",
                          spec("--publish-camera-id")),
      tracked(),
      tools::help_paragraph<Options>("                        Red rings are sent as robots_yellow, blue rings as\n"
                                     "                        robots_blue, robot_id = marker ID mod 64.\n"),
  };
}

}  // namespace mrt::publish
