#include "pose_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

namespace mrt::replay {
namespace {

const char* color_name(mrt_color c) { return c == MRT_COLOR_BLUE ? "blue" : "red"; }

// Fixed decimals keep lines short and stable: 1/1000 px is far below the
// tracker's accuracy, and floats printed in full would pretend otherwise.
std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// 0 is what the library reports while an estimated radius is not known yet.
std::string radius_text(float radius_px) { return radius_px > 0 ? fixed(radius_px, 2) : "null"; }

// ', "rejected": {"no ring": 2, ...}' in reason order, only reasons that
// occurred; "" when the frame rejected nothing, so clean frames stay short.
std::string rejected_member(const mrt_frame_info& info) {
  std::string members;
  for (int i = 0; i < MRT_REJECT_REASONS; ++i) {
    if (info.rejected[i] == 0) continue;
    const char* name = mrt_reject_reason_name(static_cast<mrt_reject_reason>(i));
    if (!members.empty()) members += ", ";
    members += "\"" + std::string(name) + "\": " + std::to_string(info.rejected[i]);
  }
  return members.empty() ? "" : ", \"rejected\": {" + members + "}";
}

// ', "tracks": [{"track": 3, "id": 5, "x": ..., "visibility": 1.000}, ...]'
// (shared/MARKER.md, Tracks); "" without --track.
std::string tracks_member(const FrameResult& r) {
  if (!r.has_tracks) return "";
  std::string s = ", \"tracks\": [";
  for (size_t i = 0; i < r.tracks.size(); ++i) {
    const mrt_track& t = r.tracks[i];
    if (i) s += ", ";
    s += "{\"track\": " + std::to_string(t.track) + ", \"id\": " + std::to_string(t.id);
    // A calibrated rig's tracks are on the field (its pixels belong to
    // several cameras): mm, mm/s, under "field" as MARKER.md has it.
    const std::string motion = "\"x\": " + fixed(t.x, r.tracks_in_field ? kFieldDecimals : kPositionDecimals) +
                               ", \"y\": " + fixed(t.y, r.tracks_in_field ? kFieldDecimals : kPositionDecimals) +
                               ", \"heading\": " + fixed(t.heading, kHeadingDecimals) + ", \"vx\": " +
                               fixed(t.vx, 2) + ", \"vy\": " + fixed(t.vy, 2) + ", \"omega\": " + fixed(t.omega, 3);
    s += r.tracks_in_field ? ", \"field\": {" + motion + "}" : ", " + motion;
    s += ", \"visibility\": " + fixed(t.visibility, 3) + ", \"age_s\": " + fixed(t.age_s, 3) +
         ", \"since_seen_s\": " + fixed(t.since_seen_s, 3) + ", \"confirmed\": " +
         (t.confirmed ? "true" : "false") + ", \"color\": \"" + color_name(t.color) + "\"}";
  }
  return s + "]";
}

// ', "field": {"x": mm, "y": mm, "heading": rad}, "camera": k, "cameras": [..]'
// (MARKER.md, Field coordinates) for a pose from calibrated cameras; "" else.
std::string field_members(const mrt_pose& p) {
  if (p.camera_mask == 0 || !std::isfinite(p.field_x)) return "";  // not from calibrated cameras
  std::string seen;
  for (int k = 0; k < 32; ++k)
    if ((p.camera_mask >> k) & 1u) seen += (seen.empty() ? "" : ", ") + std::to_string(k);
  return ", \"field\": {\"x\": " + fixed(p.field_x, kFieldDecimals) + ", \"y\": " + fixed(p.field_y, kFieldDecimals) +
         ", \"heading\": " + fixed(p.field_heading, kHeadingDecimals) + "}, \"camera\": " + std::to_string(p.camera) +
         ", \"seen_by\": [" + seen + "]";
}

}  // namespace

double as_written(double value, int decimals) {
  const std::string text = fixed(value, decimals);
  return text == "null" ? value : std::strtod(text.c_str(), nullptr);
}

std::string format_json_line(const FrameResult& r) {
  std::string s =
      "{\"frame\": " + std::to_string(r.frame) + ", \"source\": " +
      nlohmann::json(r.source).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
      ", \"robots\": [";
  for (size_t i = 0; i < r.poses.size(); ++i) {
    const mrt_pose& p = r.poses[i];
    if (i) s += ", ";
    s += "{\"id\": " + std::to_string(p.id) + ", \"x\": " + fixed(p.x, kPositionDecimals) +
         ", \"y\": " + fixed(p.y, kPositionDecimals) +
         ", \"heading\": " + fixed(p.heading, kHeadingDecimals) +
         ", \"confidence\": " + fixed(p.confidence, 3) + ", \"radius\": " + fixed(p.radius, 2) +
         ", \"color\": \"" + color_name(p.color) + "\"" + field_members(p) + "}";
  }
  s += "]" + tracks_member(r) + ", \"radius_px\": " + radius_text(r.info.radius_px) + rejected_member(r.info) +
       (r.info.id_conflicts ? ", \"id_conflicts\": " + std::to_string(r.info.id_conflicts) : std::string()) +
       (r.info.ids_by_elimination ? ", \"ids_by_elimination\": " + std::to_string(r.info.ids_by_elimination)
                                  : std::string()) +
       (r.info.white_balanced_regions
            ? ", \"white_balanced_regions\": " + std::to_string(r.info.white_balanced_regions)
            : std::string()) +
       ", \"flags\": " + std::to_string(r.flags) + ", \"ms\": " + fixed(r.total_ms, 3) + "}\n";
  return s;
}

std::string csv_header() { return "frame,source,id,x,y,heading,confidence,radius\n"; }

std::string format_csv_rows(const FrameResult& r) {
  std::string s;
  const std::string src = csv_field(r.source);
  for (const mrt_pose& p : r.poses)
    s += std::to_string(r.frame) + "," + src + "," + std::to_string(p.id) + "," +
         fixed(p.x, kPositionDecimals) + "," + fixed(p.y, kPositionDecimals) + "," +
         fixed(p.heading, kHeadingDecimals) + "," + fixed(p.confidence, 3) + "," + fixed(p.radius, 2) + "\n";
  return s;
}

PoseWriter::~PoseWriter() {
  if (owns_file_ && out_) {
    std::fclose(out_);
    std::remove(temp_path_.c_str());
  }
}

bool PoseWriter::open(const std::string& path, bool csv, std::string& error) {
  csv_ = csv;
  if (path.empty()) {
    out_ = stdout;
  } else {
    path_ = path;
    temp_path_ = path + ".tmp." + std::to_string(::getpid());
    out_ = std::fopen(temp_path_.c_str(), "wb");
    if (!out_) {
      error = path + ": cannot write: " + std::strerror(errno);
      return false;
    }
    owns_file_ = true;
  }
  return !csv_ || put(csv_header(), error);
}

bool PoseWriter::put(const std::string& text, std::string& error) {
  if (std::fwrite(text.data(), 1, text.size(), out_) == text.size()) return true;
  error =
      (path_.empty() ? std::string("stdout") : path_) + ": write failed: " + std::strerror(errno);
  return false;
}

bool PoseWriter::write(const FrameResult& r, std::string& error) {
  if (!put(csv_ ? format_csv_rows(r) : format_json_line(r), error)) return false;
  // On stdout each line goes out as soon as it is complete, for pipes that
  // consume poses live; a file is flushed once at the end.
  if (!owns_file_ && std::fflush(out_) != 0) {
    error = std::string("stdout: write failed: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool PoseWriter::commit(std::string& error) {
  if (!owns_file_) {
    if (std::fflush(out_) == 0) return true;
    error = std::string("stdout: write failed: ") + std::strerror(errno);
    return false;
  }
  const bool flushed = std::fflush(out_) == 0;
  const bool closed = std::fclose(out_) == 0;
  out_ = nullptr;
  owns_file_ = false;
  if (!flushed || !closed) {
    error = path_ + ": write failed: " + std::strerror(errno);
    std::remove(temp_path_.c_str());
    return false;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    error = path_ + ": cannot rename " + temp_path_ + " to it: " + std::strerror(errno);
    std::remove(temp_path_.c_str());
    return false;
  }
  return true;
}

}  // namespace mrt::replay
