#include "sequence_spec.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace mrt::render {
void bad_sequence(const std::string& why) { throw std::invalid_argument("sequence: " + why); }

namespace {

bool in(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN

}  // namespace

void validate_sequence(const SequenceSpec& s) {
  if (!in(s.fps, 0.1, 10000)) bad_sequence("fps must be 0.1..10000");
  if (s.frames < 1 || s.frames > 1000000) bad_sequence("frames must be 1..1000000");
  if (!in(s.max_speed_px_s, 1e-3, 1e5)) bad_sequence("max speed must be 0.001..100000 px/s");
  if (!in(s.min_speed_share, 0.01, 1)) bad_sequence("min speed share must be 0.01..1");
  if (!in(s.max_turn_rad_s, 0, 100)) bad_sequence("max turn must be 0..100 rad/s");
  if (!in(s.max_accel_px_s2, 0, 1e6)) bad_sequence("max acceleration must be 0..1e6 px/s^2");
  if (!in(s.segment_s_min, 1e-3, 1e4) || !in(s.segment_s_max, s.segment_s_min, 1e4))
    bad_sequence("segment durations must be 0.001..10000 s, min <= max");
  if (!in(s.straight_share, 0, 1)) bad_sequence("straight share must be 0..1");
  if (!in(s.convoy_s_min, 0, 1e4) || !in(s.convoy_s_max, s.convoy_s_min, 1e4))
    bad_sequence("convoy durations must be 0..10000 s, min <= max");
  if (!in(s.convoy_cooldown_s, 0, 1e4)) bad_sequence("convoy cooldown must be 0..10000 s");
  if (!in(s.parting_turn_share, 0, 1)) bad_sequence("parting turn share must be 0..1");
  if (!in(s.exposure_ms, 0, 1000)) bad_sequence("exposure must be 0..1000 ms");
  // The renderer draws one marker position per px of travel, up to 200 px.
  if (!(s.max_speed_px_s * s.exposure_ms / 1000 <= 200))
    bad_sequence("max speed x exposure must be at most 200 px of travel per exposure");
  if (!in(s.hide_fraction, 0, 1)) bad_sequence("hide fraction must be 0..1");
  if (!in(s.misprint_fraction, 0, 1)) bad_sequence("misprint fraction must be 0..1");
  if (!(s.hide_fraction + s.misprint_fraction <= 1)) bad_sequence("hide and misprint fractions must add up to at most 1");
  for (const HiddenSpan& h : s.hidden_spans)
    if (h.id < 0 || h.id > 127 || h.from < 0 || h.to < h.from || h.to >= s.frames)
      bad_sequence("hidden span " + std::to_string(h.id) + ":" + std::to_string(h.from) + ":" + std::to_string(h.to) +
          " wants an ID 0..127 and frames FROM <= TO within 0.." + std::to_string(s.frames - 1));
  if (s.substeps_per_frame < 1 || s.substeps_per_frame > 4096) bad_sequence("substeps per frame must be 1..4096");
  if (s.max_contacts_per_substep_per_robot < 1) bad_sequence("contacts per substep must be at least 1");
}

bool parse_hidden_span(const std::string& text, HiddenSpan& out, std::string& error) {
  long v[3];
  const char* p = text.c_str();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    errno = 0;
    v[k] = std::strtol(p, &end, 10);
    const char want = k < 2 ? ':' : '\0';
    if (end == p || errno || *end != want || *p == '+' || *p == ' ') {
      error = "wants ID:FROM:TO (a robot's truth ID, its first and last hidden frame), got '" + text + "'";
      return false;
    }
    p = end + (k < 2 ? 1 : 0);
  }
  if (v[0] < 0 || v[0] > 127 || v[1] < 0 || v[2] < v[1]) {
    error = "wants ID 0..127 and frames 0 <= FROM <= TO, got '" + text + "'";
    return false;
  }
  out = {static_cast<int>(v[0]), v[1], v[2]};
  return true;
}

}  // namespace mrt::render
