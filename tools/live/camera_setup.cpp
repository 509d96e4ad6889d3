#include "camera_setup.hpp"

#include <cmath>

namespace mrt::live {
namespace {

// Turns a GError into the error text and clears it; true if there was one.
bool take(GError*& e, const std::string& what, std::string& error) {
  if (!e) return false;
  error = what + ": " + e->message;
  g_clear_error(&e);
  return true;
}

}  // namespace

bool open_camera(const std::string& id, const CameraSettings& s, OpenCamera& out,
                 std::string& error) {
  GError* e = nullptr;
  OpenCamera c;
  c.camera = arv_camera_new(id.c_str(), &e);
  if (!c.camera) {
    error = "camera '" + id + "': cannot open: " + (e ? e->message : "not found");
    g_clear_error(&e);
    return false;
  }
  const std::string name = "camera '" + id + "'";
  auto fail = [&](const std::string& what) {
    close_camera(c);
    error = name + ": " + what;
    return false;
  };
  {
    const char* model = arv_camera_get_model_name(c.camera, nullptr);
    const char* serial = arv_camera_get_device_serial_number(c.camera, nullptr);
    c.description = std::string(model ? model : "?") + " " + (serial ? serial : "?");
  }
  std::string why;
  arv_camera_set_pixel_format_from_string(c.camera, s.pixel_format.c_str(), &e);
  if (take(e, "pixel format " + s.pixel_format, why)) return fail(why);

  int wmin = 0, wmax = 0, hmin = 0, hmax = 0;
  arv_camera_get_width_bounds(c.camera, &wmin, &wmax, &e);
  if (!e) arv_camera_get_height_bounds(c.camera, &hmin, &hmax, &e);
  if (take(e, "region bounds", why)) return fail(why);
  const int w = s.width > 0 ? s.width : wmax - s.x_offset;
  const int h = s.height > 0 ? s.height : hmax - s.y_offset;
  arv_camera_set_region(c.camera, s.x_offset, s.y_offset, w, h, &e);
  if (take(e, "region " + std::to_string(w) + "x" + std::to_string(h), why)) return fail(why);
  int x, y;
  arv_camera_get_region(c.camera, &x, &y, &c.width, &c.height, &e);
  if (take(e, "region", why)) return fail(why);
  if (c.width != w || c.height != h || x != s.x_offset || y != s.y_offset)
    return fail("asked for region " + std::to_string(w) + "x" + std::to_string(h) + "+" +
                std::to_string(s.x_offset) + "+" + std::to_string(s.y_offset) +
                ", the camera set " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                "+" + std::to_string(x) + "+" + std::to_string(y));

  if (!s.trigger.empty()) {
    arv_camera_set_trigger(c.camera, s.trigger.c_str(), &e);
    if (take(e, "trigger " + s.trigger, why)) return fail(why);
  } else {
    arv_camera_clear_triggers(c.camera, nullptr);  // some cameras have none: not an error
    if (s.frequency > 0) {
      arv_camera_set_frame_rate(c.camera, s.frequency, &e);
      if (take(e, "frame rate", why)) return fail(why);
    }
    double f = arv_camera_get_frame_rate(c.camera, &e);
    if (e) g_clear_error(&e);
    else c.frequency = f;
  }
  if (s.exposure_us >= 0) {
    arv_camera_set_exposure_time(c.camera, s.exposure_us, &e);
    if (take(e, "exposure", why)) return fail(why);
  }
  if (s.gain >= 0) {
    arv_camera_set_gain(c.camera, s.gain, &e);
    if (take(e, "gain", why)) return fail(why);
  }
  if (arv_camera_is_gv_device(c.camera)) {
    if (s.packet_size > 0) {
      arv_camera_gv_set_packet_size(c.camera, s.packet_size, &e);
      if (take(e, "packet size", why)) return fail(why);
    } else {
      // Finds the largest packet that reaches us, so jumbo frames are used
      // where the path allows them and 1500-byte frames still work.
      arv_camera_gv_auto_packet_size(c.camera, &e);
      if (take(e, "packet size negotiation", why)) return fail(why);
    }
    if (s.packet_delay_ns >= 0) {
      arv_camera_gv_set_packet_delay(c.camera, s.packet_delay_ns, &e);
      if (take(e, "packet delay", why)) return fail(why);
    }
  }
  if (arv_camera_is_gv_device(c.camera)) {
    const unsigned packet = arv_camera_gv_get_packet_size(c.camera, nullptr);
    c.description += ", " + std::to_string(packet) + "-byte packets";
  }
  c.payload = arv_camera_get_payload(c.camera, &e);
  if (take(e, "payload size", why)) return fail(why);

  c.stream = arv_camera_create_stream(c.camera, nullptr, nullptr, &e);
  if (!c.stream) {
    take(e, "cannot create its stream", why);
    return fail(why.empty() ? "cannot create its stream" : why);
  }
  if (ARV_IS_GV_STREAM(c.stream)) {
    g_object_set(c.stream, "packet-resend",
                 s.packet_resend ? ARV_GV_STREAM_PACKET_RESEND_ALWAYS
                                 : ARV_GV_STREAM_PACKET_RESEND_NEVER,
                 nullptr);
    if (s.socket_buffer_bytes > 0)
      g_object_set(c.stream, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_FIXED,
                   "socket-buffer-size", s.socket_buffer_bytes, nullptr);
    else
      g_object_set(c.stream, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
  }
  for (int i = 0; i < s.buffers; ++i)
    arv_stream_push_buffer(c.stream, arv_buffer_new(c.payload, nullptr));
  arv_camera_set_acquisition_mode(c.camera, ARV_ACQUISITION_MODE_CONTINUOUS, nullptr);
  arv_camera_start_acquisition(c.camera, &e);
  if (take(e, "cannot start acquisition", why)) return fail(why);
  out = c;
  return true;
}

void close_camera(OpenCamera& c) {
  if (c.camera) arv_camera_stop_acquisition(c.camera, nullptr);
  if (c.stream) g_object_unref(c.stream);
  if (c.camera) g_object_unref(c.camera);
  c = OpenCamera{};
}

void stream_packet_counts(ArvStream* stream, uint64_t& missing, uint64_t& resent) {
  missing = resent = 0;
  if (stream && ARV_IS_GV_STREAM(stream)) {
    guint64 r = 0, m = 0;
    arv_gv_stream_get_statistics(ARV_GV_STREAM(stream), &r, &m);
    missing = m;
    resent = r;
  }
}

}  // namespace mrt::live
