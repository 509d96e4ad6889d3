#include "truth_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "pose_writer.hpp"

namespace fs = std::filesystem;

namespace mrt::replay {
namespace {

// Python's round(x, 3) for the values score.py prints.
double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string truth_stem(const std::string& source) {
  return fs::path(fs::path(source).filename()).stem().string();
}

}  // namespace

bool TruthScoring::open(const std::string& dir, std::string& error) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    error = dir + ": --truth needs a folder of NAME.json files";
    return false;
  }
  dir_ = dir;
  return true;
}

bool TruthScoring::add(const std::string& source, const std::vector<mrt_pose>& poses,
                       std::string& error) {
  const std::string stem = truth_stem(source);
  const fs::path path = fs::path(dir_) / (stem + ".json");
  std::error_code ec;
  if (!fs::exists(path, ec)) return true;
  tools::Truth truth;
  if (!tools::read_truth(path.string(), truth, error)) return false;
  seen_.insert(stem);
  std::vector<tools::ScoredPose> scored;
  scored.reserve(poses.size());
  for (const mrt_pose& p : poses)
    scored.push_back({p.id, as_written(p.x, kPositionDecimals), as_written(p.y, kPositionDecimals),
                      as_written(p.heading, kHeadingDecimals), !std::isnan(p.heading)});
  scorer_.add_frame(truth, scored);
  return true;
}

bool TruthScoring::finish(tools::Summary& out, std::string& error) {
  std::vector<std::string> unseen;
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    if (p.extension() == ".json" && !seen_.count(p.stem().string())) unseen.push_back(p.string());
  }
  if (ec) {
    error = dir_ + ": cannot list truth folder: " + ec.message();
    return false;
  }
  std::sort(unseen.begin(), unseen.end());
  for (const std::string& path : unseen) {
    tools::Truth truth;
    if (!tools::read_truth(path, truth, error)) return false;
    scorer_.add_missing_frame(truth);
  }
  out = scorer_.summary();
  return true;
}

std::string format_score_text(const tools::Summary& s) {
  char heading[32] = "n/a";
  if (s.heading_rms_deg) std::snprintf(heading, sizeof heading, "%.3f deg", *s.heading_rms_deg);
  char b[400];
  std::snprintf(b, sizeof b,
                "truth: %d frames: precision %.3f %%, recall %.3f %% (pooled %.3f %%, %.3f %%), "
                "ID accuracy %.3f %% (unknown %.3f %%, wrong %.3f %%), position RMS %.3f px, heading RMS %s "
                "(tp %d, fp %d, fn %d)\n",
                s.frames, s.precision, s.recall, s.pooled_precision, s.pooled_recall, s.id_accuracy,
                s.id_unknown, s.id_wrong, s.pos_rms_px, heading, s.tp, s.fp, s.fn);
  return b;
}

std::string format_score_json(const tools::Summary& s) {
  nlohmann::ordered_json j;
  j["label"] = "";
  j["frames"] = s.frames;
  j["precision"] = round3(s.precision);
  j["recall"] = round3(s.recall);
  j["pooled_precision"] = round3(s.pooled_precision);
  j["pooled_recall"] = round3(s.pooled_recall);
  j["id_accuracy"] = round3(s.id_accuracy);
  j["id_unknown"] = round3(s.id_unknown);
  j["id_wrong"] = round3(s.id_wrong);
  j["pos_rms_px"] = round3(s.pos_rms_px);
  j["heading_rms_deg"] = s.heading_rms_deg ? nlohmann::ordered_json(round3(*s.heading_rms_deg))
                                           : nlohmann::ordered_json(nullptr);
  // Field coordinates come with a calibration, which replay has none of.
  j["field_rms_mm"] = nullptr;
  j["tp"] = s.tp;
  j["fp"] = s.fp;
  j["fn"] = s.fn;
  return j.dump() + "\n";
}

bool write_score_json(const std::string& path, const tools::Summary& s, std::string& error) {
  // Temporary file + rename, like the pose output: never a half line.
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << format_score_json(s);
    out.flush();
    if (!out) {
      error = path + ": cannot write the score";
      std::remove(temp.c_str());
      return false;
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    error = path + ": cannot write the score (rename failed)";
    std::remove(temp.c_str());
    return false;
  }
  return true;
}

}  // namespace mrt::replay
