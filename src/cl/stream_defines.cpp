#include "cl/stream_defines.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "detect/circle_offsets.hpp"

namespace mrt::cl {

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
    << " -DMRT_STREAM_OFFSETS=";
  for (size_t k = 0; k < offsets.size(); ++k)
    o << (k ? "," : "") << offsets[k].s[0] << "," << offsets[k].s[1];
  return o.str();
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

}  // namespace mrt::cl
