#include "camera_limits.hpp"

#include <cstdio>

namespace mrt::live {
namespace {

std::string text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

template <class T>
std::string range_text(const Range<T>& r) {
  return text(static_cast<double>(r.min)) + ".." + text(static_cast<double>(r.max));
}

// "" or the refusal of one value.
template <class T>
std::string outside(const char* option, T value, const Range<T>& r, const char* feature) {
  if (!r.known) return std::string(option) + " " + text(static_cast<double>(value)) +
                       ": the camera has no " + feature;
  if (value < r.min || value > r.max)
    return std::string(option) + " " + text(static_cast<double>(value)) +
           " is outside the camera's " + range_text(r);
  return "";
}

}  // namespace

bool read_camera_limits(ArvCamera* c, CameraLimits& out, std::string& error) {
  GError* e = nullptr;
  auto failed = [&](const char* what) {
    if (!e) return false;
    error = std::string("cannot read its ") + what + " range: " + e->message;
    g_clear_error(&e);
    return true;
  };
  CameraLimits l;
  arv_camera_get_sensor_size(c, &l.sensor_width, &l.sensor_height, &e);
  if (e) {  // no SensorWidth: the width at offset 0 bounds the region
    g_clear_error(&e);
    l.sensor_width = l.sensor_height = 0;
  }
  arv_camera_get_width_bounds(c, &l.width.min, &l.width.max, &e);
  if (failed("width")) return false;
  arv_camera_get_height_bounds(c, &l.height.min, &l.height.max, &e);
  if (failed("height")) return false;
  l.width.known = l.height.known = true;
  if (l.sensor_width <= 0) l.sensor_width = l.width.max;
  if (l.sensor_height <= 0) l.sensor_height = l.height.max;
  arv_camera_get_x_offset_bounds(c, &l.x_offset.min, &l.x_offset.max, &e);
  l.x_offset.known = !e;
  g_clear_error(&e);
  arv_camera_get_y_offset_bounds(c, &l.y_offset.min, &l.y_offset.max, &e);
  l.y_offset.known = !e;
  g_clear_error(&e);
  if (arv_camera_is_frame_rate_available(c, nullptr)) {
    arv_camera_get_frame_rate_bounds(c, &l.frame_rate.min, &l.frame_rate.max, &e);
    if (failed("frame rate")) return false;
    l.frame_rate.known = true;
  }
  if (arv_camera_is_exposure_time_available(c, nullptr)) {
    arv_camera_get_exposure_time_bounds(c, &l.exposure_us.min, &l.exposure_us.max, &e);
    if (failed("exposure time")) return false;
    l.exposure_us.known = true;
  }
  if (arv_camera_is_gain_available(c, nullptr)) {
    arv_camera_get_gain_bounds(c, &l.gain.min, &l.gain.max, &e);
    if (failed("gain")) return false;
    l.gain.known = true;
  }
  if (arv_camera_is_gv_device(c) && arv_camera_is_feature_available(c, "GevSCPSPacketSize", nullptr)) {
    gint64 lo = 0, hi = 0;
    arv_camera_get_integer_bounds(c, "GevSCPSPacketSize", &lo, &hi, &e);
    if (failed("packet size")) return false;
    l.packet_size = {true, static_cast<int>(lo), static_cast<int>(hi)};
  }
  out = l;
  return true;
}

std::string check_settings(const CameraSettings& s, const CameraLimits& l) {
  std::string why;
  if (s.width > 0 && !(why = outside("--width", s.width, l.width, "width")).empty()) return why;
  if (s.height > 0 && !(why = outside("--height", s.height, l.height, "height")).empty())
    return why;
  if (s.x_offset > 0 && !(why = outside("--x-offset", s.x_offset, l.x_offset, "x offset")).empty())
    return why;
  if (s.y_offset > 0 && !(why = outside("--y-offset", s.y_offset, l.y_offset, "y offset")).empty())
    return why;
  // The region must lie on the sensor: offset + size within it.
  if (s.x_offset + (s.width > 0 ? s.width : 0) > l.sensor_width)
    return "--x-offset " + text(s.x_offset) + " + --width " + text(s.width) +
           " reach past the sensor's " + text(l.sensor_width) + " columns";
  if (s.y_offset + (s.height > 0 ? s.height : 0) > l.sensor_height)
    return "--y-offset " + text(s.y_offset) + " + --height " + text(s.height) +
           " reach past the sensor's " + text(l.sensor_height) + " rows";
  if (s.x_offset >= l.sensor_width)
    return "--x-offset " + text(s.x_offset) + " leaves no column of the sensor's " +
           text(l.sensor_width);
  if (s.y_offset >= l.sensor_height)
    return "--y-offset " + text(s.y_offset) + " leaves no row of the sensor's " +
           text(l.sensor_height);
  if (s.frequency > 0 && !(why = outside("--frequency", s.frequency, l.frame_rate, "frame rate")).empty())
    return why;
  if (s.exposure_us >= 0 &&
      !(why = outside("--exposure", s.exposure_us, l.exposure_us, "exposure time")).empty())
    return why;
  if (s.gain >= 0 && !(why = outside("--gain", s.gain, l.gain, "gain")).empty()) return why;
  if (s.packet_size > 0 &&
      !(why = outside("--gv-packet-size", s.packet_size, l.packet_size, "GigE Vision packet size"))
           .empty())
    return why;
  return "";
}

}  // namespace mrt::live
