// The constant-velocity Kalman filter of one coordinate: state (value,
// rate), white-noise acceleration. x, y and heading each have one; with an
// isotropic pose noise the axes are independent, so three 2-state filters
// are the 6-state filter exactly, at a fraction of its cost. Heading is the
// same model with innovations wrapped to (-pi, pi].
#pragma once

namespace mrt::track {

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

struct CvAxis {
  double value = 0, rate = 0;
  // Covariance of (value, rate).
  double p_vv = 0, p_vr = 0, p_rr = 0;

  // Starts at a measured value with variance value_var and an unknown rate
  // of variance rate_var.
  void start(double measured, double value_var, double rate_var);
  // Moves the state dt seconds on, adding the discrete white-noise
  // acceleration of RMS accel_rms (its variance over dt).
  void predict(double dt, double accel_rms);
  // The innovation variance of a measurement with variance meas_var.
  double innovation_var(double meas_var) const { return p_vv + meas_var; }
  // Takes a measurement; `wrapped` treats value as an angle.
  void update(double measured, double meas_var, bool wrapped);
  // The variance of value dt seconds on without process noise: how far the
  // prediction alone can be off (the gate's statistical part).
  double predicted_var(double dt) const { return p_vv + 2 * dt * p_vr + dt * dt * p_rr; }
};

}  // namespace mrt::track
