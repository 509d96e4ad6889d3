// What a camera accepts, read from the device before anything is set, and
// the check of the user's settings against it: a value out of range is
// refused with one line naming the option, the value and the camera's
// range, before the camera streams a single frame.
#pragma once

#include <arv.h>

#include <string>

#include "live_options.hpp"

namespace mrt::live {

template <class T>
struct Range {
  bool known = false;  // false: the camera does not have the feature
  T min{}, max{};
};

struct CameraLimits {
  int sensor_width = 0, sensor_height = 0;  // offset + size must fit in these
  Range<int> width, height, x_offset, y_offset;
  Range<double> frame_rate;   // frames/s
  Range<double> exposure_us;
  Range<double> gain;
  Range<int> packet_size;     // GevSCPSPacketSize, bytes (GigE Vision only)
};

// Reads the ranges; a feature the camera lacks is left unknown, an error
// reading one that it has fails with the feature named.
bool read_camera_limits(ArvCamera* camera, CameraLimits& out, std::string& error);

// "" when every value the user gave lies in the camera's ranges, else the
// first one that does not: "--width 4096 is outside the camera's 1..2048".
// A value given for a feature the camera lacks is refused as well.
std::string check_settings(const CameraSettings& settings, const CameraLimits& limits);

}  // namespace mrt::live
