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
  t.missed_round_wait_ns = static_cast<int64_t>(config.missed_round_wait_periods * t.period_s * 1e9);
  return t;
}

std::optional<Match> match_frames(const std::vector<std::vector<Candidate>>& per_camera,
                                  uint64_t tolerance_ns, const std::vector<uint64_t>& last_used_ns,
                                  int64_t now_steady_ns, int64_t stale_ns, const MissedRounds& missed,
                                  int64_t* retry_at_steady_ns) {
  if (retry_at_steady_ns) *retry_at_steady_ns = 0;
  Match m;
  m.picks.assign(per_camera.size(), Candidate{-1, 0, 0, 0});
  bool any = false;
  uint64_t reference = 0;
  std::vector<bool> fresh(per_camera.size(), false);
  // Per camera its newest frame's timestamp.
  std::vector<uint64_t> newest_ns(per_camera.size(), 0);
  uint64_t top = 0;
  for (size_t c = 0; c < per_camera.size(); ++c) {
    const auto& list = per_camera[c];
    if (list.empty()) continue;
    const auto newest = std::max_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.timestamp_ns < b.timestamp_ns;
    });
    if (now_steady_ns - newest->arrival_steady_ns > stale_ns) continue;
    fresh[c] = true;
    newest_ns[c] = newest->timestamp_ns;
    top = std::max(top, newest->timestamp_ns);
    reference = any ? std::min(reference, newest->timestamp_ns) : newest->timestamp_ns;
    any = true;
  }
  if (!any) return std::nullopt;
  // A round some triggered camera missed: a camera whose newest frame is of
  // an earlier round than the newest one (older by more than the
  // tolerance) is left out of it, once wait_ns says its frame is not
  // coming; the others set the reference.
  bool leave_out_behind = false;
  if (missed.enabled) {
    uint64_t ready_reference = top;
    for (size_t c = 0; c < per_camera.size(); ++c) {
      if (!fresh[c]) continue;
      if (newest_ns[c] + tolerance_ns < top) {
        fresh[c] = false;
        leave_out_behind = true;
      } else {
        ready_reference = std::min(ready_reference, newest_ns[c]);
      }
    }
    if (leave_out_behind) reference = ready_reference;
  }
  for (size_t c = 0; c < per_camera.size(); ++c) {
    if (!fresh[c]) continue;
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
  if (leave_out_behind) {
    // The round's first frame arrived wait_ns ago: what has not come is not coming.
    int64_t first_arrival = INT64_MAX;
    for (const Candidate& k : m.picks)
      if (k.slot >= 0) first_arrival = std::min(first_arrival, k.arrival_steady_ns);
    if (now_steady_ns - first_arrival < missed.wait_ns) {
      if (retry_at_steady_ns) *retry_at_steady_ns = first_arrival + missed.wait_ns;
      return std::nullopt;
    }
  }
  m.reference_ns = reference;
  return m;
}

}  // namespace mrt::live
