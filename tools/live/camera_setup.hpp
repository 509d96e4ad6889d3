// One GigE Vision camera through aravis: open it by address, serial or ID,
// apply the settings, and make its stream with its own pool of buffers.
#pragma once

#include <arv.h>

#include <string>

#include "live_options.hpp"

namespace mrt::live {

struct OpenCamera {
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  std::string description;  // "model serial (address)"
  int width = 0, height = 0;
  size_t payload = 0;
  double frequency = 0;  // what the camera accepted, 0 if unknown / triggered
};

// Opens and sets up the camera and starts acquisition. On failure returns
// false with `error` naming the camera and the setting that failed, and
// leaves `out` empty.
bool open_camera(const std::string& id, const CameraSettings& settings, OpenCamera& out,
                 std::string& error);

// Stops acquisition (if the camera still answers) and releases everything.
void close_camera(OpenCamera& cam);

// Missing and resent packets of a GigE Vision stream (0 for other kinds).
void stream_packet_counts(ArvStream* stream, uint64_t& missing, uint64_t& resent);

}  // namespace mrt::live
