#include "track_stage.hpp"

namespace mrt::replay {

namespace {
std::string library_error(const std::string &what, mrt_status s) {
  return what + ": " + mrt_status_string(s) + ": " + mrt_last_error();
}
}  // namespace

TrackStage::~TrackStage() { mrt_filter_destroy(filter_); }

bool TrackStage::open(const mrt_filter_params &params, bool field_units, std::string &error) {
  field_units_ = field_units;
  const mrt_status s = mrt_filter_create(&params, &filter_);
  if (s != MRT_SUCCESS) error = library_error("--track: cannot create the filter", s);
  return s == MRT_SUCCESS;
}

bool TrackStage::add(FrameResult &r, double timestamp_s, std::string &error) {
  if (started_ && timestamp_s <= last_s_) timestamp_s = last_s_ + kTimeStepS;
  started_ = true;
  last_s_ = timestamp_s;
  const std::vector<mrt_pose> *poses = &r.poses;
  if (field_units_) {
    field_poses_ = r.poses;
    for (mrt_pose &p : field_poses_) {
      p.x = p.field_x;
      p.y = p.field_y;
      p.heading = p.field_heading;
    }
    poses = &field_poses_;
  }
  mrt_status s = mrt_filter_update(filter_, poses->data(), poses->size(), timestamp_s);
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
  r.tracks_in_field = field_units_;
  return true;
}

}  // namespace mrt::replay
