// --record DIR: the tracked frames exactly as tracked, laid out so that
// mrt-replay replays them (DIR/camN/NNNNNN.pgm for 2 x 2, DIR/cam0 for one
// camera, DIR/arena for other layouts), with DIR/frames.jsonl holding each
// frame's camera frame IDs and timestamps and DIR/session.json the setup.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "live_options.hpp"

namespace mrt::live {

class SessionRecorder {
 public:
  SessionRecorder() = default;
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;
  ~SessionRecorder();

  bool open(const LiveOptions& options, int tile_width, int tile_height, std::string& error);
  // tiles as given to the tracker, or the merged arena frame when `merged`
  // is not empty; meta is frames.jsonl's line without the newline.
  bool write(const std::string& name, const std::vector<const uint8_t*>& tiles,
             const std::vector<uint8_t>& merged, const std::string& meta, std::string& error);
  // The mrt-replay command line that replays the recording.
  const std::string& replay_command() const { return replay_command_; }

 private:
  std::string dir_, replay_command_;
  std::vector<std::string> folders_;
  int tile_w_ = 0, tile_h_ = 0, arena_w_ = 0, arena_h_ = 0;
  FILE* frames_ = nullptr;
};

}  // namespace mrt::live
