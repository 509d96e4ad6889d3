#include "track_stage.hpp"

namespace mrt::replay {

namespace {
std::string library_error(const std::string &what, mrt_status s) {
  return what + ": " + mrt_status_string(s) + ": " + mrt_last_error();
}
}  // namespace

TrackStage::~TrackStage() { mrt_filter_destroy(filter_); }

bool TrackStage::open(const mrt_filter_params &params, std::string &error) {
  const mrt_status s = mrt_filter_create(&params, &filter_);
  if (s != MRT_SUCCESS) error = library_error("--track: cannot create the filter", s);
  return s == MRT_SUCCESS;
}

bool TrackStage::add(FrameResult &r, double timestamp_s, std::string &error) {
  if (started_ && timestamp_s <= last_s_) timestamp_s = last_s_ + kTimeStepS;
  started_ = true;
  last_s_ = timestamp_s;
  mrt_status s = mrt_filter_update(filter_, r.poses.data(), r.poses.size(), timestamp_s);
  if (s != MRT_SUCCESS) {
    error = library_error("--track: frame " + std::to_string(r.frame), s);
    return false;
  }
  size_t n = 0;
  s = mrt_filter_tracks(filter_, r.tracks.data(), r.tracks.size(), &n);
  if (s == MRT_CAPACITY_TOO_SMALL) {
    r.tracks.resize(n);
    s = mrt_filter_tracks(filter_, r.tracks.data(), r.tracks.size(), &n);
  }
  if (s != MRT_SUCCESS) {
    error = library_error("--track", s);
    return false;
  }
  r.tracks.resize(n);
  r.has_tracks = true;
  return true;
}

}  // namespace mrt::replay
