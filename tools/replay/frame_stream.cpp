#include "frame_stream.hpp"

namespace mrt::replay {
namespace {

std::string size_text(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

}  // namespace

std::unique_ptr<FrameStream> FrameStream::open(const std::vector<std::string>& inputs, bool tiles,
                                               std::string& error) {
  std::vector<std::unique_ptr<FrameSource>> opened;
  for (const std::string& path : inputs) {
    auto s = open_input(path, error);
    if (!s) return nullptr;
    opened.push_back(std::move(s));
  }
  if (tiles) {
    if (opened.size() != 4) {
      error = "--tiles needs exactly four inputs, got " + std::to_string(opened.size());
      return nullptr;
    }
    return std::unique_ptr<FrameStream>(new FrameStream(std::move(opened)));
  }
  std::vector<std::unique_ptr<FrameSource>> one;
  one.push_back(concat_sources(std::move(opened)));
  return std::unique_ptr<FrameStream>(new FrameStream(std::move(one)));
}

bool FrameStream::check_size(const Frame& frame, const std::string& part_name, const Mosaic& m,
                             std::string& error) {
  if (first_width_ == 0) {
    first_width_ = m.width;
    first_height_ = m.height;
    return true;
  }
  if (m.width == first_width_ && m.height == first_height_) return true;
  error = part_name + " (frame " + std::to_string(frame.index) + ") is " +
          size_text(m.width, m.height) + " but the first frame" + (frame.tiled() ? " tile" : "") +
          " was " + size_text(first_width_, first_height_);
  return false;
}

ReadStatus FrameStream::next(Frame& frame, std::string& error) {
  frame.index = index_;
  if (sources_.size() == 4) return next_tiles(frame, error);
  frame.parts.assign(1, Mosaic{});
  ReadStatus s = sources_[0]->next(frame.source, frame.parts[0], error);
  if (s != ReadStatus::kFrame) return s;
  if (!check_size(frame, frame.source, frame.parts[0], error)) return ReadStatus::kError;
  ++index_;
  return ReadStatus::kFrame;
}

ReadStatus FrameStream::next_tiles(Frame& frame, std::string& error) {
  frame.parts.assign(4, Mosaic{});
  std::string names[4];
  int ended = 0;
  for (int c = 0; c < 4; ++c) {
    ReadStatus s = sources_[c]->next(names[c], frame.parts[c], error);
    if (s == ReadStatus::kError) return s;
    if (s == ReadStatus::kEnd) ++ended;
  }
  if (ended == 4) return ReadStatus::kEnd;
  if (ended) {
    error = "the four camera inputs have different frame counts: ";
    for (int c = 0; c < 4; ++c) {
      if (c) error += ", ";
      error += "camera " + std::to_string(c) +
               (frame.parts[c].pixels.empty() ? " ended after " + std::to_string(index_) + " frames"
                                              : " has more");
    }
    return ReadStatus::kError;
  }
  for (int c = 0; c < 4; ++c)
    if (!check_size(frame, "camera " + std::to_string(c) + " " + names[c], frame.parts[c], error))
      return ReadStatus::kError;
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
