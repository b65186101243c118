// SpeedProfile: the prescribed shaft speed of a run-up (docs/design.md §4.8, [runup]): constant,
// linear ramp, the paper's cosine ramp (eq. A1) or a table. Speed, acceleration and the
// shaft angle (the integral of the speed, in closed form: the unbalance phase uses it).
// Before t = 0 the speed is held at its value at t = 0 (used for settling).
#pragma once

#include <utility>
#include <vector>

#include "io/case_spec.h"

namespace whirl {

class SpeedProfile {
 public:
  // Validates the [runup] fields the chosen kind uses; throws std::invalid_argument naming
  // the field, its value and the expected constraint.
  explicit SpeedProfile(const RunupSpec& spec);
  static SpeedProfile constant(double speed_hz);

  double speed(double t) const;         // rad/s
  double acceleration(double t) const;  // rad/s^2
  double angle(double t) const;         // rad, integral of speed from 0 to t
  double max_speed() const;             // rad/s over all t
  // The lowest and highest speed over [0, until], Hz: what a run of that duration reaches.
  std::pair<double, double> reached_speeds_hz(double until) const;
  // Times where the acceleration jumps (ramp ends, table knots); the integrator stops there.
  const std::vector<double>& breakpoints() const { return breakpoints_; }

 private:
  SpeedProfile() = default;

  SpeedProfileKind kind_ = SpeedProfileKind::kConstant;
  double omega_start_ = 0.0, omega_end_ = 0.0;  // rad/s
  double t_hold_ = 0.0, t_ramp_end_ = 0.0;      // t_B, t_C of eq. (A1)
  std::vector<double> times_, omegas_;          // table knots, rad/s
  std::vector<double> knot_angles_;             // angle at each table knot
  std::vector<double> breakpoints_;
};

}  // namespace whirl
