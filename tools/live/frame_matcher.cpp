#include "frame_matcher.hpp"

#include <algorithm>
#include <cstdint>

namespace mrt::live {

bool any_fresh_camera(const std::vector<std::vector<Candidate>>& per_camera,
                      int64_t now_steady_ns, int64_t stale_ns) {
  for (const auto& list : per_camera)
    for (const Candidate& k : list)
      if (now_steady_ns - k.arrival_steady_ns <= stale_ns) return true;
  return false;
}

double period_from_intervals(std::vector<uint64_t> v, size_t min_count) {
  if (v.empty() || v.size() < min_count) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 4, v.end());
  return static_cast<double>(v[v.size() / 4]) * 1e-9;
}

MatchTiming match_timing(const std::vector<double>& measured, const std::vector<double>& nominal,
                         double user_tolerance_ms, const MatchConfig& config) {
  MatchTiming t;
  for (size_t c = 0; c < measured.size() || c < nominal.size(); ++c) {
    double p = c < measured.size() ? measured[c] : 0;
    if (p <= 0 && c < nominal.size()) p = nominal[c];
    t.period_s = std::max(t.period_s, p);
  }
  const double tolerance_s = user_tolerance_ms >= 0 ? user_tolerance_ms * 1e-3
                             : t.period_s > 0       ? config.tolerance_periods * t.period_s
                                                    : config.unmeasured_tolerance_ms * 1e-3;
  t.tolerance_ns = static_cast<uint64_t>(tolerance_s * 1e9);
  t.stale_ns = static_cast<int64_t>(
      std::max(config.stale_periods * t.period_s, config.min_stale_s) * 1e9);
  t.late_camera_ns = static_cast<int64_t>(config.late_camera_periods * t.period_s * 1e9);
  return t;
}

namespace {

// Every camera in `in`'s frame nearest `reference` among those no earlier
// arena frame used, each within the tolerance; nullopt when some has none.
std::optional<Match> match_around(const std::vector<std::vector<Candidate>>& per_camera, const std::vector<bool>& in,
                                  uint64_t reference, uint64_t tolerance_ns,
                                  const std::vector<uint64_t>& last_used_ns) {
  Match m;
  m.picks.assign(per_camera.size(), Candidate{-1, 0, 0, 0});
  for (size_t c = 0; c < per_camera.size(); ++c) {
    if (!in[c]) continue;
    // Only frames no earlier arena frame used: of two cameras half a period
    // out of phase, the frame nearest the reference is now and then the one
    // the last arena frame took, and waiting for a better one then lost a
    // frame of every camera (the free-running "unpaired" count).
    const uint64_t used = c < last_used_ns.size() ? last_used_ns[c] : 0;
    uint64_t best = UINT64_MAX;
    for (const Candidate& k : per_camera[c]) {
      if (k.timestamp_ns <= used) continue;
      const uint64_t d =
          k.timestamp_ns > reference ? k.timestamp_ns - reference : reference - k.timestamp_ns;
      if (d < best) {
        best = d;
        m.picks[c] = k;
      }
    }
    if (best > tolerance_ns) return std::nullopt;  // none new, or none near enough yet
  }
  m.reference_ns = reference;
  return m;
}

}  // namespace

std::optional<Match> match_frames(const std::vector<std::vector<Candidate>>& per_camera,
                                  uint64_t tolerance_ns, const std::vector<uint64_t>& last_used_ns,
                                  int64_t now_steady_ns, int64_t stale_ns, int64_t late_camera_ns,
                                  int64_t* retry_at_steady_ns) {
  if (retry_at_steady_ns) *retry_at_steady_ns = 0;
  const size_t n = per_camera.size();
  std::vector<bool> fresh(n, false);
  std::vector<const Candidate*> newest(n, nullptr);
  uint64_t reference = 0, top = 0;
  bool any = false;
  for (size_t c = 0; c < n; ++c) {
    const auto& list = per_camera[c];
    if (list.empty()) continue;
    const auto it = std::max_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.timestamp_ns < b.timestamp_ns;
    });
    if (now_steady_ns - it->arrival_steady_ns > stale_ns) continue;
    fresh[c] = true;
    newest[c] = &*it;
    reference = any ? std::min(reference, it->timestamp_ns) : it->timestamp_ns;
    top = std::max(top, it->timestamp_ns);
    any = true;
  }
  if (!any) return std::nullopt;
  // The reference is the laggard's newest frame.
  if (auto m = match_around(per_camera, fresh, reference, tolerance_ns, last_used_ns)) return m;
  if (late_camera_ns <= 0) return std::nullopt;
  // No arena frame of every fresh camera: the cameras whose newest frame is
  // of an earlier moment than the newest camera's are left out once their
  // next frame is late, and the others make the arena frame.
  std::vector<bool> on_time = fresh;
  bool left_out = false, waiting = false;
  int64_t retry_at = INT64_MAX;
  uint64_t on_time_reference = top;
  for (size_t c = 0; c < n; ++c) {
    if (!fresh[c]) continue;
    if (newest[c]->timestamp_ns + tolerance_ns >= top) {
      on_time_reference = std::min(on_time_reference, newest[c]->timestamp_ns);
      continue;
    }
    const int64_t give_up_at = newest[c]->arrival_steady_ns + late_camera_ns;
    if (now_steady_ns >= give_up_at) {
      on_time[c] = false;
      left_out = true;
    } else {
      waiting = true;
      retry_at = std::min(retry_at, give_up_at);
    }
  }
  if (waiting) {
    if (retry_at_steady_ns) *retry_at_steady_ns = retry_at;
    return std::nullopt;
  }
  if (!left_out) return std::nullopt;
  return match_around(per_camera, on_time, on_time_reference, tolerance_ns, last_used_ns);
}

}  // namespace mrt::live
