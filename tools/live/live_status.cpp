#include "live_status.hpp"

#include <algorithm>
#include <cstdio>

namespace mrt::live {
namespace {

std::string fmt(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string u(uint64_t v) { return std::to_string(v); }

struct Spread {
  double mean = 0, p99 = 0, max = 0;
};

Spread spread(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  s.p99 = v[std::min(v.size() - 1, static_cast<size_t>(v.size() * 0.99))];
  s.max = v.back();
  return s;
}

}  // namespace

std::string StatusReporter::line(double elapsed_s, double interval_s,
                                 const std::vector<ChannelCounters>& now, TrackerStats& t) {
  std::string s = "mrt-live: " + fmt("%.0f", elapsed_s) + " s";
  for (size_t c = 0; c < now.size(); ++c) {
    const ChannelCounters& n = now[c];
    const double fps = static_cast<double>(n.completed - last_[c].completed) / interval_s;
    s += " | cam" + std::to_string(c) + " ";
    s += n.online ? fmt("%.1f", fps) + " fps" : std::string("LOST");
    s += " " + u(n.completed) + " ok " + u(n.dropped) + " drop, pkt " + u(n.missing_packets) +
         " miss " + u(n.resent_packets) + " resent";
    last_[c] = n;
  }
  const Spread l = spread(t.latency_ms);
  s += " | tracker " + fmt("%.1f", static_cast<double>(t.frames - last_frames_) / interval_s) +
       " fps, latency " + fmt("%.1f", l.mean) + " ms (max " + fmt("%.1f", l.max) + ")";
  last_frames_ = t.frames;
  t.latency_ms.clear();
  return s;
}

std::string StatusReporter::summary(double elapsed_s, const std::vector<ChannelCounters>& now,
                                    const TrackerStats& t) const {
  std::string s = "mrt-live: summary after " + fmt("%.1f", elapsed_s) + " s\n";
  for (size_t c = 0; c < now.size(); ++c) {
    const ChannelCounters& n = now[c];
    s += "  camera " + std::to_string(c) + ": " + u(n.completed) + " frames completed (" +
         fmt("%.2f", elapsed_s > 0 ? n.completed / elapsed_s : 0) + " fps), " + u(n.dropped) +
         " dropped, " + u(n.missing_packets) + " packets missing, " + u(n.resent_packets) +
         " resent, " + u(c < t.used.size() ? t.used[c] : 0) + " tracked, lost " + u(n.lost) +
         " times, reopened " + u(n.reopened) + " times";
    // The span of frame IDs the drops are counted in: completed + dropped -
    // (drops outside it) = last - first + 1 when the IDs did not restart.
    if (n.have_ids)
      s += ", frame IDs " + u(n.first_id) + ".." + u(n.last_id) + " (" + u(n.dropped_outside) +
           " of the drops outside them)";
    s += "\n";
  }
  const Spread l = spread(t.all_latency_ms);
  s += "  tracker: " + u(t.frames) + " arena frames (" +
       fmt("%.2f", elapsed_s > 0 ? t.frames / elapsed_s : 0) + " fps), mean track time " +
       fmt("%.2f", t.frames ? t.track_ms_sum / t.frames : 0) + " ms, latency mean " +
       fmt("%.2f", l.mean) + " ms, p99 " + fmt("%.2f", l.p99) + " ms, max " + fmt("%.2f", l.max) +
       " ms\n";
  return s;
}

}  // namespace mrt::live
