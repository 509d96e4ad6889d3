#include "live_record.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "atomic_file.hpp"
#include "pgm_io.hpp"

namespace mrt::live {

namespace fs = std::filesystem;

SessionRecorder::~SessionRecorder() {
  if (frames_) std::fclose(frames_);
}

bool SessionRecorder::open(const LiveOptions& o, int tile_width, int tile_height,
                           std::string& error) {
  dir_ = o.record_dir;
  tile_w_ = tile_width;
  tile_h_ = tile_height;
  arena_w_ = o.columns * tile_width;
  arena_h_ = o.rows * tile_height;
  const bool tiles = o.columns == 2 && o.rows == 2;
  const bool single = o.columns == 1 && o.rows == 1;
  if (tiles)
    folders_ = {"cam0", "cam1", "cam2", "cam3"};
  else
    folders_ = {single ? "cam0" : "arena"};
  std::error_code ec;
  if (fs::exists(dir_ / fs::path("frames.jsonl"), ec)) {
    error = "--record " + dir_ + ": holds a recording already (frames.jsonl); pick a new folder";
    return false;
  }
  for (const auto& f : folders_) {
    fs::create_directories(fs::path(dir_) / f, ec);
    if (ec) {
      error = "--record " + dir_ + ": cannot create " + f + ": " + ec.message();
      return false;
    }
  }
  const char* bayer = mrt_bayer_name(o.tracker.params.bayer);
  replay_command_ = "mrt-replay --bayer " + std::string(bayer ? bayer : "GRBG");
  // The radius options as given, so the replay looks for the same rings.
  auto radius_option = [&](const char* name, float value) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", static_cast<double>(value));
    replay_command_ += std::string(" ") + name + " " + b;
  };
  radius_option("--radius", o.tracker.params.radius_px);
  if (o.tracker.params.radius_min_px > 0) radius_option("--radius-min", o.tracker.params.radius_min_px);
  if (o.tracker.params.radius_max_px > 0) radius_option("--radius-max", o.tracker.params.radius_max_px);
  if (!o.tracker.params.unique_ids) replay_command_ += " --repeated-ids";
  if (tiles) replay_command_ += " --tiles";
  for (const auto& f : folders_) replay_command_ += " " + (fs::path(dir_) / f).string();

  nlohmann::json session = {{"cameras", o.cameras},
                            {"layout", std::to_string(o.columns) + "x" + std::to_string(o.rows)},
                            {"pixel_format", o.camera.pixel_format},
                            {"bayer", bayer ? bayer : "GRBG"},
                            {"radius_px", o.tracker.params.radius_px},
                            {"tile_width", tile_width},
                            {"tile_height", tile_height},
                            {"replay", replay_command_}};
  if (!mrt::tools::write_file_atomically(
          (fs::path(dir_) / "session.json").string(),
          [&](std::ostream& out) { return static_cast<bool>(out << session.dump(1) << "\n"); },
          error))
    return false;
  const std::string frames = (fs::path(dir_) / "frames.jsonl").string();
  frames_ = std::fopen(frames.c_str(), "wb");
  if (!frames_) {
    error = frames + ": cannot write: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool SessionRecorder::write(const std::string& name, const std::vector<const uint8_t*>& tiles,
                            const std::vector<uint8_t>& merged, const std::string& meta,
                            std::string& error) {
  if (!merged.empty()) {
    if (!mrt::tools::write_pgm((fs::path(dir_) / folders_[0] / name).string(), merged.data(),
                               arena_w_, arena_h_, arena_w_, error))
      return false;
  } else {
    for (size_t c = 0; c < folders_.size(); ++c)
      if (!mrt::tools::write_pgm((fs::path(dir_) / folders_[c] / name).string(), tiles[c],
                                 tile_w_, tile_h_, tile_w_, error))
        return false;
  }
  // One line per frame, flushed, so a session cut short still describes
  // every frame it wrote.
  if (std::fprintf(frames_, "%s\n", meta.c_str()) < 0 || std::fflush(frames_) != 0) {
    error = dir_ + "/frames.jsonl: write failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace mrt::live
