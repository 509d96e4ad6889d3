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
  bool ptp = false;      // IEEE 1588 offered and enabled: its timestamps are on a shared clock
  unsigned packet_size = 0;  // GVSP bytes in use (GigE Vision)
  std::string address;       // IPv4 address where known ("" otherwise)
};

// Opens and sets up the camera and starts acquisition. `id` is an IP
// address, an aravis device ID or a plain serial number (GV02), looked up in
// aravis' device list (aravis itself opens only IDs such as Aravis-GV02). On failure returns
// false with `error` naming the camera and the setting that failed, and
// leaves `out` empty.
bool open_camera(const std::string& id, const CameraSettings& settings, OpenCamera& out,
                 std::string& error);

// Fires one software trigger (TriggerSoftware); false with the reason when
// the camera refused it or did not answer.
bool fire_software_trigger(const OpenCamera& cam, std::string& error);

// Stops acquisition (if the camera still answers: a camera that does not
// would cost aravis' command retries, seconds) and releases everything.
void close_camera(OpenCamera& cam);

// Whether the camera answers a GVCP read now (true where that cannot be
// asked: no address known).
bool camera_answers(const std::string& address);

// Missing and resent packets of a GigE Vision stream (0 for other kinds).
void stream_packet_counts(ArvStream* stream, uint64_t& missing, uint64_t& resent);

}  // namespace mrt::live
