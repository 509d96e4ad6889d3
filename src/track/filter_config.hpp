// Every threshold of the multi-robot filter, named once. The C API's
// mrt_filter_params mirrors the tunable ones (src/api/filter.cpp converts);
// their defaults live here and nowhere else. Lengths, speeds and
// accelerations are in the units of the poses (pixels by default: R = 13 px
// for a 10 cm marker, 260 px/m).
#pragma once

#include <cstddef>

namespace mrt::track {

struct FilterConfig {
  // Gating. The largest speed bounds the step of a track whose velocity is
  // not known yet (one pose); the largest acceleration bounds how far a
  // robot can leave the path its filter predicts, a t^2 / 2 after t unseen
  // (and never more than the predicted step plus the largest speed's).
  // 700 px/s is 2.7 m/s at 260 px/m. 20000 px/s^2 (77 m/s^2) is not a
  // drive's acceleration but a bump's: a robot that hits a wall or another
  // robot at 1.2 m/s and bounces back reverses within one 30 fps frame
  // (shared/testdata/seq16 has such bounces), 11 px off its prediction;
  // still below the 2 R = 26 px between touching robots' centres.
  double max_speed = 700.0;
  double max_acceleration = 20000.0;
  // The gate adds this many standard deviations of the prediction and the
  // pose's noise to the acceleration bound.
  double gate_sigmas = 4.0;

  // The Kalman model: white-noise acceleration, per axis.
  double position_noise = 0.15;  // a pose's RMS error per axis (the decoder's single-frame RMS is 0.02-0.3 px)
  double heading_noise = 0.02;   // rad, a heading's RMS error
  double acceleration_noise = 800.0;         // RMS acceleration, 3 m/s^2 at 260 px/m
  double angular_acceleration_noise = 40.0;  // rad/s^2
  // RMS of the unknown angular rate of a heading's first measurement.
  double initial_angular_speed = 10.0;  // rad/s

  // Track life.
  double coast_s = 0.5;            // a confirmed track unseen this long ends
  double tentative_coast_s = 0.1;  // the same for a track not confirmed yet
  int confirm_hits = 3;            // poses that confirm a track
  std::size_t max_tracks = 1024;   // new poses start no track past this many

  // IDs: a vote of each pose's confidence, decaying with id_memory_s.
  double id_memory_s = 1.0;
  double id_min_support = 0.5;   // a track reports an ID once its vote holds this much
  double id_switch_ratio = 2.0;  // and changes it only for one with this many times its support
  // Association cost, in squared Mahalanobis units, of a pose whose read ID
  // is not the track's: touching robots stay apart where their positions
  // alone are close to a tie.
  double id_mismatch_cost = 9.0;
  // A track the gates left without a pose takes a pose that reads its own
  // reported ID within the largest speed's reach of where it was last seen
  // (plus gate_sigmas of the pose noise): a bump harder than
  // max_acceleration (a robot reversed by a wall within one frame) keeps
  // its track. The reach is below the 2 R between touching robots' centres
  // at 30 fps, and only a pose that no gated track took qualifies, so it
  // takes no robot from its neighbour.
  bool reacquire_by_id = true;

  // Not tunable: a pair's cost is below this always, so the assignment
  // takes every pair the gates allow before it leaves one out.
  static constexpr double kMissCost = 1e6;
};

}  // namespace mrt::track
