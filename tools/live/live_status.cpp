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
    if (c < t.unmatched.size())
      s += ", unmatched " + u(t.unmatched[c].busy) + " busy " + u(t.unmatched[c].unpaired) +
           " unpaired";
    last_[c] = n;
  }
  const Spread l = spread(t.latency_ms);
  s += " | tracker " + fmt("%.1f", static_cast<double>(t.frames - last_frames_) / interval_s) +
       " fps, latency " + fmt("%.1f", l.mean) + " ms (max " + fmt("%.1f", l.max) + "), match ±" +
       fmt("%.1f", t.tolerance_ms) + " ms (" + t.clock + ")";
  last_frames_ = t.frames;
  t.latency_ms.clear();
  return s;
}

std::string StatusReporter::summary(double elapsed_s, const std::vector<ChannelCounters>& now,
                                    const TrackerStats& t) const {
  std::string s = "mrt-live: summary after " + fmt("%.1f", elapsed_s) + " s\n";
  for (size_t c = 0; c < now.size(); ++c) {
    const ChannelCounters& n = now[c];
    // The rate over the session clock: frames completed since it started.
    const uint64_t in_session = n.completed - (c < start_.size() ? start_[c].completed : 0);
    s += "  camera " + std::to_string(c) + ": " + u(n.completed) + " frames completed (" +
         fmt("%.2f", elapsed_s > 0 ? in_session / elapsed_s : 0) + " fps over the session), " +
         u(n.dropped) +
         " dropped, " + u(n.missing_packets) + " packets missing, " + u(n.resent_packets) +
         " resent, " + u(c < t.used.size() ? t.used[c] : 0) + " tracked, lost " + u(n.lost) +
         " times, reopened " + u(n.reopened) + " times";
    // The span of frame IDs the drops are counted in: completed + dropped -
    // (drops outside it) = last - first + 1 when the IDs did not restart.
    // The spans of frame IDs the drops are counted in, one per open:
    // completed + dropped - (drops outside them) = the frames in them.
    if (!n.spans.empty()) {
      s += ", frame IDs ";
      for (size_t k = 0; k < n.spans.size(); ++k)
        s += (k ? ", " : "") + u(n.spans[k].first) + ".." + u(n.spans[k].last);
      s += " (" + u(n.dropped_outside) + " of the drops outside them)";
    }
    if (c < t.unmatched.size()) {
      const UnmatchedFrames& m = t.unmatched[c];
      s += "; " + u(m.total()) + " in no arena frame: " + u(m.busy) +
           " superseded while the tracker was busy, " + u(m.unpaired) +
           " with no frame of every other camera within " + fmt("%.1f", t.tolerance_ms) +
           " ms, " + u(m.edges) + " before its first or after its last arena frame; left out of " +
           u(m.left_out) + " arena frames";
    }
    s += "\n";
  }
  const Spread l = spread(t.all_latency_ms);
  s += "  tracker: " + u(t.frames) + " arena frames (" +
       fmt("%.2f", elapsed_s > 0 ? t.frames / elapsed_s : 0) + " fps), mean track time " +
       fmt("%.2f", t.frames ? t.track_ms_sum / t.frames : 0) + " ms, latency mean " +
       fmt("%.2f", l.mean) + " ms, p99 " + fmt("%.2f", l.p99) + " ms, max " + fmt("%.2f", l.max) +
       " ms; frames matched on the " + t.clock + " clock within " + fmt("%.1f", t.tolerance_ms) +
       " ms (measured frame period " + fmt("%.1f", t.period_ms) + " ms)" +
       (t.black_frames ? ", " + u(t.black_frames) + " all black (every camera lost)" : "") + "\n";
  if (t.trigger.on) {
    const uint64_t real = t.frames - t.black_frames;
    s += "  trigger: " + u(t.trigger.rounds) + " software triggers to every camera at " +
         fmt("%g", t.trigger.frequency) + " Hz (" + u(t.trigger.late) +
         " rounds late), " + u(real) + " arena frames of them (" +
         fmt("%.2f", t.trigger.rounds ? 100.0 * real / t.trigger.rounds : 0) + " %)\n";
  }
  return s;
}

}  // namespace mrt::live
