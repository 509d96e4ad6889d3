#include "cl/stream_defines.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "detect/circle_offsets.hpp"

namespace mrt::cl {

namespace {

std::string offsets_text(const std::vector<cl_short2> &offsets) {
  std::ostringstream o;
  for (size_t k = 0; k < offsets.size(); ++k) o << (k ? "," : "") << offsets[k].s[0] << "," << offsets[k].s[1];
  return o.str();
}

std::string number(float v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

std::string stream_defines(const detect::DetectionConfig &cfg, int streams) {
  if (streams != 1 && streams != 2 && streams != 4)
    throw std::invalid_argument("streams must be 1, 2 or 4 (cameras per stream 4, 2 or 1)");
  if (cfg.width <= 0 || cfg.width % 2 || cfg.height <= 0 || cfg.height % 2)
    throw std::invalid_argument("the frame width and height must be positive and even");
  if (cfg.grid_height() < 2 * streams)
    throw std::invalid_argument("the frame is too low for that many streams");
  const auto offsets = detect::circle_offsets(cfg.circle_radius, cfg.votes);
  std::ostringstream o;
  o << "-DMRT_STREAM_WIDTH=" << cfg.width << " -DMRT_STREAM_STEP=" << cfg.step << " -DMRT_STREAM_BANDS=" << streams
    << " -DMRT_STREAM_RADIUS=" << detect::max_offset(offsets) << " -DMRT_STREAM_VOTES=" << cfg.votes
    << " -DMRT_STREAM_OFFSETS=" << offsets_text(offsets) << " -DMRT_STREAM_RADIUS_PX=" << number(cfg.radius_px);
  return o.str();
}

std::string emulated_stream_options(const detect::DetectionConfig &cfg, int streams) {
  return "-DMRT_STREAM_EMULATE=1 " + stream_defines(cfg, streams);
}

StreamBand stream_band(const detect::DetectionConfig &cfg, int radius, int streams, int b) {
  const int gh = cfg.grid_height(), step = cfg.step;
  StreamBand s{};
  s.g0 = b * gh / streams;
  s.g1 = (b + 1) * gh / streams;
  s.e0 = std::max(0, s.g0 - radius);
  s.e1 = std::min(gh, s.g1 + radius);
  s.m0 = std::max(0, s.e0 - 1);
  s.m1 = std::min(gh, s.e1 + 1);
  s.y0 = std::max(0, s.m0 * step - 1);
  s.y1 = std::min(cfg.height, (s.m1 - 1) * step + 2);
  return s;
}

StreamSizes parse_stream_sizes(const std::string &options) {
  std::map<std::string, std::string> defs;
  std::istringstream in(options);
  std::string tok;
  while (in >> tok) {
    if (tok == "-D") {
      if (!(in >> tok)) break;
    } else if (tok.compare(0, 2, "-D") == 0) {
      tok = tok.substr(2);
    } else {
      continue;
    }
    const auto eq = tok.find('=');
    defs[tok.substr(0, eq)] = eq == std::string::npos ? "1" : tok.substr(eq + 1);
  }
  auto get_int = [&](const char *name, int lo, int hi) {
    const auto it = defs.find(name);
    if (it == defs.end())
      throw std::invalid_argument(std::string("its build options do not name ") + name +
                                  " (write its record with mrt-clc --record FILE --stream ...)");
    char *end = nullptr;
    errno = 0;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (errno || end == it->second.c_str() || *end || v < lo || v > hi)
      throw std::invalid_argument(std::string("its build options give ") + name + "=" + it->second +
                                  ", not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return int(v);
  };
  StreamSizes s;
  s.width = get_int("MRT_STREAM_WIDTH", 2, 65534);
  s.step = get_int("MRT_STREAM_STEP", 1, 2);
  s.bands = get_int("MRT_STREAM_BANDS", 1, 4);
  s.radius = get_int("MRT_STREAM_RADIUS", 0, 1000);
  s.votes = get_int("MRT_STREAM_VOTES", 1, 1024);
  const auto off = defs.find("MRT_STREAM_OFFSETS");
  if (off == defs.end()) throw std::invalid_argument("its build options do not name MRT_STREAM_OFFSETS");
  s.offsets = off->second;
  const auto rpx = defs.find("MRT_STREAM_RADIUS_PX");
  if (rpx != defs.end()) s.radius_px = rpx->second;
  const auto emu = defs.find("MRT_STREAM_EMULATE");
  s.emulated = emu != defs.end() && emu->second != "0";
  return s;
}

std::string stream_mismatch(const StreamSizes &s, const detect::DetectionConfig &cfg) {
  if (s.width != cfg.width)
    return "the streaming binary was built for frame width " + std::to_string(s.width) +
           " (MRT_STREAM_WIDTH), the tracker's width is " + std::to_string(cfg.width);
  if (s.step != cfg.step)
    return "the streaming binary was built for downscale " + std::to_string(s.step == 2 ? 1 : 0) +
           " (MRT_STREAM_STEP=" + std::to_string(s.step) + "), the tracker's downscale is " +
           std::to_string(cfg.step == 2 ? 1 : 0);
  if (s.votes != cfg.votes)
    return "the streaming binary was built for " + std::to_string(s.votes) +
           " votes (MRT_STREAM_VOTES), the tracker's votes is " + std::to_string(cfg.votes);
  const auto offsets = detect::circle_offsets(cfg.circle_radius, cfg.votes);
  const int radius = detect::max_offset(offsets);
  const std::string binary_r = s.radius_px.empty() ? "" : "radius_px " + s.radius_px + " ";
  if (s.radius != radius)
    return "the streaming binary was built for " + binary_r + "(MRT_STREAM_RADIUS=" + std::to_string(s.radius) +
           "), the tracker's radius_px is " + number(cfg.radius_px) + " (MRT_STREAM_RADIUS=" +
           std::to_string(radius) + ")";
  if (s.offsets != offsets_text(offsets))
    return "the streaming binary was built for " + binary_r + "(MRT_STREAM_OFFSETS=" + s.offsets +
           "), the tracker's radius_px is " + number(cfg.radius_px) + " (MRT_STREAM_OFFSETS=" +
           offsets_text(offsets) + ")";
  if (s.bands != 1 && s.bands != 2 && s.bands != 4)
    return "the streaming binary has " + std::to_string(s.bands) + " streams (MRT_STREAM_BANDS); mrt runs 1, 2 or 4";
  if (cfg.grid_height() < 2 * s.bands)
    return "the tracker's height " + std::to_string(cfg.height) + " is too low for the streaming binary's " +
           std::to_string(s.bands) + " streams (MRT_STREAM_BANDS)";
  return "";
}

}  // namespace mrt::cl
