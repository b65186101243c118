// RunupTolerances: IDA's absolute tolerances per component of the run-up's y. Per free
// DOF: translations atol, rotations atol / l (l the shortest distance between shaft nodes);
// velocities the position tolerance times omega_v = max(omega_ref, highest natural
// frequency of the undamped structure with the massless DOFs condensed), except the DOFs a
// film acts on, which keep omega_ref; ring speeds rtol omega_ref; ring angles the phase
// error rtol allows over one second at omega_ref. docs/numerics.md, "Run-up: tolerances
// per DOF kind". Private to transient/.
#pragma once

#include <Eigen/Core>

#include "transient/reduced_dae.h"

namespace whirl {

class RunupTolerances {
 public:
  // atol, rtol: the [runup] tolerances; omega_ref: the highest shaft speed, rad/s. Throws
  // std::runtime_error when the massless DOFs cannot be condensed statically.
  RunupTolerances(const ReducedDae& dae, double atol, double rtol, double omega_ref);

  double rtol() const { return rtol_; }
  // Absolute tolerances per free DOF.
  const Eigen::VectorXd& position() const { return position_; }
  const Eigen::VectorXd& velocity() const { return velocity_; }
  double velocity_frequency() const { return velocity_frequency_; }  // omega_v, rad/s
  // Per component of y (ReducedDae's layout).
  Eigen::VectorXd absolute(const ReducedDae& dae) const;

 private:
  double rtol_ = 0.0, omega_ref_ = 0.0;
  Eigen::VectorXd position_, velocity_;
  double velocity_frequency_ = 0.0;
};

// sqrt of the largest eigenvalue of K x = omega^2 M x over the DOFs with mass, the
// massless ones condensed statically (RunupStatistics::velocity_tolerance_frequency).
double highest_natural_frequency(const SparseMatrix& mass, const SparseMatrix& stiffness);

}  // namespace whirl
