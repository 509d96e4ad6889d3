#include "frame_stream.hpp"

namespace mrt::replay {
namespace {

std::string size_text(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

}  // namespace

std::unique_ptr<FrameStream> FrameStream::open(const std::vector<std::string>& inputs, bool tiles,
                                               bool per_camera, std::string& error) {
  std::vector<std::unique_ptr<FrameSource>> opened;
  for (const std::string& path : inputs) {
    auto s = open_input(path, error);
    if (!s) return nullptr;
    opened.push_back(std::move(s));
  }
  if (per_camera) return std::unique_ptr<FrameStream>(new FrameStream(std::move(opened), true));
  if (tiles) {
    if (opened.size() != 4) {
      error = "--tiles needs exactly four inputs, got " + std::to_string(opened.size());
      return nullptr;
    }
    return std::unique_ptr<FrameStream>(new FrameStream(std::move(opened), false));
  }
  std::vector<std::unique_ptr<FrameSource>> one;
  one.push_back(concat_sources(std::move(opened)));
  return std::unique_ptr<FrameStream>(new FrameStream(std::move(one), false));
}

bool FrameStream::check_size(const Frame& frame, size_t part, const std::string& part_name, const Mosaic& m,
                             std::string& error) {
  if (first_width_.size() <= part) {
    first_width_.resize(part + 1, 0);
    first_height_.resize(part + 1, 0);
  }
  if (first_width_[part] == 0) {
    first_width_[part] = m.width;
    first_height_[part] = m.height;
    return true;
  }
  if (m.width == first_width_[part] && m.height == first_height_[part]) return true;
  error = part_name + " (frame " + std::to_string(frame.index) + ") is " + size_text(m.width, m.height) +
          " but the first frame" + (frame.parts.size() > 1 ? " of that camera" : "") + " was " +
          size_text(first_width_[part], first_height_[part]);
  return false;
}

ReadStatus FrameStream::next(Frame& frame, std::string& error) {
  frame.index = index_;
  if (per_camera_ || sources_.size() == 4) return next_tiles(frame, error);
  frame.parts.assign(1, Mosaic{});
  ReadStatus s = sources_[0]->next(frame.source, frame.parts[0], error);
  if (s != ReadStatus::kFrame) return s;
  if (!check_size(frame, 0, frame.source, frame.parts[0], error)) return ReadStatus::kError;
  ++index_;
  return ReadStatus::kFrame;
}

ReadStatus FrameStream::next_tiles(Frame& frame, std::string& error) {
  const size_t n = sources_.size();
  frame.parts.assign(n, Mosaic{});
  frame.per_camera = per_camera_;
  std::vector<std::string> names(n);
  size_t ended = 0;
  for (size_t c = 0; c < n; ++c) {
    ReadStatus s = sources_[c]->next(names[c], frame.parts[c], error);
    if (s == ReadStatus::kError) return s;
    if (s == ReadStatus::kEnd) ++ended;
  }
  if (ended == n) return ReadStatus::kEnd;
  if (ended) {
    error = "the " + std::to_string(n) + " camera inputs have different frame counts: ";
    for (size_t c = 0; c < n; ++c) {
      if (c) error += ", ";
      error += "camera " + std::to_string(c) +
               (frame.parts[c].pixels.empty() ? " ended after " + std::to_string(index_) + " frames"
                                              : " has more");
    }
    return ReadStatus::kError;
  }
  for (size_t c = 0; c < n; ++c)
    if (!check_size(frame, c, "camera " + std::to_string(c) + " " + names[c], frame.parts[c], error))
      return ReadStatus::kError;
  // Tiles of one 2 x 2 mosaic are one size; a calibrated rig's cameras may differ.
  if (!per_camera_) {
    for (size_t c = 1; c < n; ++c) {
      if (frame.parts[c].width == frame.parts[0].width && frame.parts[c].height == frame.parts[0].height) continue;
      error = "camera " + std::to_string(c) + " " + names[c] + " (frame " + std::to_string(frame.index) + ") is " +
              size_text(frame.parts[c].width, frame.parts[c].height) + " but camera 0's tile is " +
              size_text(frame.parts[0].width, frame.parts[0].height) + ": --tiles needs four tiles of one size";
      return ReadStatus::kError;
    }
  }
  // Tiles are named after camera 0, whose names match the arena truth files.
  frame.source = names[0];
  ++index_;
  return ReadStatus::kFrame;
}

std::optional<size_t> FrameStream::frame_count() const {
  std::optional<size_t> least;
  for (const auto& s : sources_) {
    auto n = s->frame_count();
    if (!n) return std::nullopt;
    if (!least || *n < *least) least = n;
  }
  return least;
}

}  // namespace mrt::replay
