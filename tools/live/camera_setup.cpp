#include "camera_setup.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "camera_limits.hpp"
#include "gvcp_control_probe.hpp"

namespace mrt::live {
namespace {

// Turns a GError into the error text and clears it; true if there was one.
bool take(GError*& e, const std::string& what, std::string& error) {
  if (!e) return false;
  error = what + ": " + e->message;
  g_clear_error(&e);
  return true;
}

// The MTU of the local interface that holds `address` (IPv4 text); 0 when
// not found.
int interface_mtu(const std::string& address) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return 0;
  std::string name;
  for (ifaddrs* a = list; a && name.empty(); a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char b[INET_ADDRSTRLEN];
    ::inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, b, sizeof b);
    if (address == b) name = a->ifa_name;
  }
  ::freeifaddrs(list);
  if (name.empty()) return 0;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return 0;
  ifreq r{};
  std::strncpy(r.ifr_name, name.c_str(), IFNAMSIZ - 1);
  const int mtu = ::ioctl(fd, SIOCGIFMTU, &r) == 0 ? r.ifr_mtu : 0;
  ::close(fd);
  return mtu;
}

// The local address aravis talks to a GigE Vision camera from.
std::string local_address(ArvCamera* camera) {
  ArvDevice* d = arv_camera_get_device(camera);
  if (!ARV_IS_GV_DEVICE(d)) return "";
  GSocketAddress* sa = arv_gv_device_get_interface_address(ARV_GV_DEVICE(d));
  if (!sa || !G_IS_INET_SOCKET_ADDRESS(sa)) return "";
  gchar* t = g_inet_address_to_string(g_inet_socket_address_get_address(G_INET_SOCKET_ADDRESS(sa)));
  std::string out = t ? t : "";
  g_free(t);
  return out;
}

// Leaving out --gv-packet-size: the largest packet that gets through. With
// test packets (GevSCPSFireTestPacket) aravis finds it on the real path;
// a camera without them gets the largest its range and the local link's
// MTU allow (a GVSP packet's size counts its IP and UDP headers).
bool negotiate_packet_size(ArvCamera* camera, const CameraLimits& limits, std::string& how,
                           std::string& error) {
  GError* e = nullptr;
  if (arv_camera_is_feature_available(camera, "GevSCPSFireTestPacket", nullptr)) {
    arv_camera_gv_auto_packet_size(camera, &e);
    how = "negotiated with test packets";
    return !take(e, "packet size negotiation", error);
  }
  const int mtu = interface_mtu(local_address(camera));
  if (!limits.packet_size.known || mtu <= 0) {
    how = "the camera's (no test packets, link MTU unknown)";
    return true;
  }
  gint64 step = arv_camera_get_integer_increment(camera, "GevSCPSPacketSize", nullptr);
  if (step <= 0) step = 1;
  int size = std::min(limits.packet_size.max, mtu);
  size = static_cast<int>(limits.packet_size.min +
                          (size - limits.packet_size.min) / step * step);
  arv_camera_gv_set_packet_size(camera, size, &e);
  if (take(e, "packet size " + std::to_string(size), error)) return false;
  how = "the largest of the camera's " + std::to_string(limits.packet_size.min) + ".." +
        std::to_string(limits.packet_size.max) + " within the link's MTU " + std::to_string(mtu);
  return true;
}

// The camera's trigger source that `wanted` names, ignoring case (line1 ->
// Line1); "" with the sources it has in `offered` when none does.
std::string trigger_source_of(ArvCamera* camera, const std::string& wanted, std::string& offered) {
  guint n = 0;
  const char** names = arv_camera_dup_available_trigger_sources(camera, &n, nullptr);
  std::string found;
  auto lower = [](std::string t) {
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  for (guint i = 0; i < n; ++i) {
    offered += std::string(offered.empty() ? "" : ", ") + names[i];
    if (lower(names[i]) == lower(wanted)) found = names[i];
  }
  g_free(names);
  if (offered.empty()) offered = "none";
  return found;
}

// Enables IEEE 1588 (PTP) where the camera offers it, under either name
// GenICam cameras use; false where it has neither.
bool enable_ptp(ArvCamera* camera) {
  for (const char* f : {"PtpEnable", "GevIEEE1588"}) {
    if (!arv_camera_is_feature_available(camera, f, nullptr)) continue;
    GError* e = nullptr;
    arv_camera_set_boolean(camera, f, TRUE, &e);
    if (!e) return true;
    g_clear_error(&e);
  }
  return false;
}

const char* const kInUse =
    "another application controls it (its control channel is taken); close that program "
    "(arv-viewer, arv-camera-test, another mrt-live) first";

// The device aravis lists under an ID, serial number or address.
struct ListedDevice {
  std::string id, address;  // "" when not listed
};
// refresh: ask the network again (a discovery, about 1 s); else the list
// of the last discovery, so four cameras named by serial cost one.
ListedDevice listed_device(const std::string& name, bool refresh) {
  if (refresh) arv_update_device_list();
  for (unsigned i = 0; i < arv_get_n_devices(); ++i) {
    const char* id = arv_get_device_id(i);
    const char* serial = arv_get_device_serial_nbr(i);
    const char* address = arv_get_device_address(i);
    if ((id && name == id) || (serial && name == serial) || (address && name == address))
      return {id ? id : "", address ? address : ""};
  }
  return {};
}

}  // namespace

bool fire_software_trigger(const OpenCamera& cam, std::string& error) {
  if (!cam.camera) return error = "closed", false;
  GError* e = nullptr;
  arv_camera_software_trigger(cam.camera, &e);
  return !take(e, "software trigger", error);
}

bool open_camera(const std::string& id, const CameraSettings& s, OpenCamera& out,
                 std::string& error) {
  GError* e = nullptr;
  OpenCamera c;
  // One look at the device list: a plain serial number (aravis finds only
  // IDs such as Aravis-GV02) becomes its ID, and the camera's address is
  // known for the control probe. An IP address needs no list.
  in_addr ip{};
  std::string open_as = id, address;
  if (::inet_pton(AF_INET, id.c_str(), &ip) == 1) {
    address = id;
  } else {
    ListedDevice d = listed_device(id, false);
    if (d.id.empty()) d = listed_device(id, true);
    if (!d.id.empty()) open_as = d.id;
    address = d.address;
  }
  // Asked before aravis opens it, which takes seconds on a camera in use.
  if (!address.empty() && probe_control(address) == ControlState::kHeld) {
    error = "camera '" + id + "': " + kInUse;
    return false;
  }
  c.camera = arv_camera_new(open_as.c_str(), &e);
  c.address = address;
  if (!c.camera) {
    error = "camera '" + id + "': cannot open: " + (e ? e->message : "not found");
    g_clear_error(&e);
    return false;
  }
  const std::string name = "camera '" + id + "'";
  // aravis opens a GigE Vision camera that another program controls, but
  // every write then times out after seconds: said at once instead.
  if (arv_camera_is_gv_device(c.camera) &&
      !arv_gv_device_is_controller(ARV_GV_DEVICE(arv_camera_get_device(c.camera)))) {
    g_object_unref(c.camera);  // not close_camera: its AcquisitionStop would time out too
    error = name + ": " + kInUse;
    return false;
  }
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
  CameraLimits limits;
  if (!read_camera_limits(c.camera, limits, why)) return fail(why);
  {
    // The rate of a triggered camera is the trigger's: not the camera's range.
    CameraSettings checked = s;
    if (s.trigger != CameraSettings::Trigger::kFreeRunning) checked.frequency = 0;
    why = check_settings(checked, limits);
    if (!why.empty()) return fail(why);
  }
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

  if (s.trigger == CameraSettings::Trigger::kFreeRunning) {
    arv_camera_clear_triggers(c.camera, nullptr);  // some cameras have none: not an error
    if (s.frequency > 0) {
      arv_camera_set_frame_rate(c.camera, s.frequency, &e);
      if (take(e, "frame rate", why)) return fail(why);
    }
    double f = arv_camera_get_frame_rate(c.camera, &e);
    if (e) g_clear_error(&e);
    else c.frequency = f;
  } else {
    std::string source = "Software", offered;
    if (s.trigger == CameraSettings::Trigger::kSoftware) {
      if (!arv_camera_is_software_trigger_supported(c.camera, nullptr))
        return fail("--trigger software: the camera has no software trigger (TriggerSoftware)");
    } else {
      source = trigger_source_of(c.camera, s.trigger_source, offered);
      if (source.empty())
        return fail("--trigger " + s.trigger_source + ": the camera's trigger sources are " +
                    offered);
    }
    arv_camera_set_trigger(c.camera, source.c_str(), &e);
    if (take(e, "trigger " + source, why)) return fail(why);
    c.frequency = s.trigger == CameraSettings::Trigger::kSoftware ? s.frequency : 0;
    c.description += ", triggered by " + source;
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
    std::string how = "as asked";
    if (s.packet_size > 0) {
      arv_camera_gv_set_packet_size(c.camera, s.packet_size, &e);
      if (take(e, "packet size", why)) return fail(why);
    } else if (!negotiate_packet_size(c.camera, limits, how, why)) {
      return fail(why);
    }
    if (s.packet_delay_ns >= 0) {
      arv_camera_gv_set_packet_delay(c.camera, s.packet_delay_ns, &e);
      if (take(e, "packet delay", why)) return fail(why);
    }
    c.packet_size = arv_camera_gv_get_packet_size(c.camera, nullptr);
    c.description += ", " + std::to_string(c.packet_size) + "-byte packets (" + how + ")";
  }
  c.ptp = enable_ptp(c.camera);
  c.description += c.ptp ? ", IEEE 1588 on" : ", no IEEE 1588";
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

bool camera_answers(const std::string& address) {
  return address.empty() || probe_control(address) != ControlState::kNoAnswer;
}

void close_camera(OpenCamera& c) {
  if (c.camera && camera_answers(c.address)) arv_camera_stop_acquisition(c.camera, nullptr);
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
