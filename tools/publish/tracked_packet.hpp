// The filter's tracks as an SSL TrackerWrapperPacket (ssl_tracked.proto):
// positions in metres and velocities in m/s on the SSL field (y up), from
// arena pixels through the same FieldMapping as the detection packets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "ssl_publisher.hpp"

namespace mrt::publish {

struct TrackedFrameOut {
  uint32_t frame_number = 0;
  double timestamp = 0;  // unix time of the data, s
  std::vector<mrt_track> tracks;
};

// A random UUID (version 4) for a publishing run: the format's way to tell
// sources apart on one network.
std::string random_uuid();

// Tracks without an ID (no robot_id to send) or without a heading (the
// format's orientation is required) are left out. Red rings are the yellow
// team, blue rings the blue team, as in the detection packets; robot id =
// ID mod 64.
std::vector<uint8_t> encode_tracker_packet(const TrackedFrameOut &frame, const FieldMapping &map,
                                           const std::string &uuid);

}  // namespace mrt::publish
