// The constant-velocity Kalman filter of one coordinate: state (value,
// rate), white-noise acceleration. x, y and heading each have one; with an
// isotropic pose noise the axes are independent, so three 2-state filters
// are the 6-state filter exactly, at a fraction of its cost. Heading is the
// same model with innovations wrapped to (-pi, pi]. Inline: the filter
// calls these three times per track and frame.
#pragma once

#include <cmath>

namespace mrt::track {

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  // Most angles are in range already (a heading, a frame's innovation):
  // std::remainder would return them unchanged, at a library call's cost
  // (7 % of the filter's instructions at 256 robots).
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2 * kPi : a;
}

struct CvAxis {
  double value = 0, rate = 0;
  // Covariance of (value, rate).
  double p_vv = 0, p_vr = 0, p_rr = 0;

  // Starts at a measured value with variance value_var and an unknown rate
  // of variance rate_var.
  void start(double measured, double value_var, double rate_var) {
    value = measured;
    rate = 0;
    p_vv = value_var;
    p_vr = 0;
    p_rr = rate_var;
  }
  // One step of dt seconds under white-noise acceleration of RMS accel_rms:
  // the same for every track of a frame, so the table makes it once.
  struct Step {
    double dt, dt2;
    // Q = a^2 [dt^4/4 dt^3/2; dt^3/2 dt^2], the noise the step adds.
    double q_vv, q_vr, q_rr;
    Step(double dt_s, double accel_rms) : dt(dt_s), dt2(dt_s * dt_s) {
      const double q = accel_rms * accel_rms;
      q_vv = q * dt2 * dt2 / 4;
      q_vr = q * dt2 * dt / 2;
      q_rr = q * dt2;
    }
  };
  // Moves the state one step on: P = F P F' + Q, F = [1 dt; 0 1].
  void predict(const Step &step) {
    value += rate * step.dt;
    p_vv += 2 * step.dt * p_vr + step.dt2 * p_rr + step.q_vv;
    p_vr += step.dt * p_rr + step.q_vr;
    p_rr += step.q_rr;
  }
  // The innovation variance of a measurement with variance meas_var.
  double innovation_var(double meas_var) const { return p_vv + meas_var; }
  // Takes a measurement; `wrapped` treats value as an angle.
  void update(double measured, double meas_var, bool wrapped) {
    double innovation = measured - value;
    if (wrapped) innovation = wrap_angle(innovation);
    const double s = p_vv + meas_var;
    const double k_value = p_vv / s, k_rate = p_vr / s;
    value += k_value * innovation;
    rate += k_rate * innovation;
    if (wrapped) value = wrap_angle(value);
    // P = (I - K H) P, in the order that reads each term before it changes.
    const double vv = p_vv, vr = p_vr;
    p_rr -= k_rate * vr;
    p_vr -= k_value * vr;
    p_vv -= k_value * vv;
  }
  // The variance of value dt seconds on without process noise: how far the
  // prediction alone can be off (the gate's statistical part).
  double predicted_var(double dt) const { return p_vv + 2 * dt * p_vr + dt * dt * p_rr; }
};

}  // namespace mrt::track
