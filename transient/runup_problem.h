// RunupProblem: the residual and iteration matrix of the run-up DAE (runup.h) that the
// SUNDIALS callbacks evaluate: ReducedDae's rows, the massless velocities' rows
// v_Z - v*_Z from MasslessBalance, and RunupJacobian. One per run; holds the workspaces
// that change during the solve. Private to transient/.
#pragma once

#include <string>
#include <vector>

#include "transient/massless_balance.h"
#include "transient/recorder.h"
#include "transient/reduced_dae.h"
#include "transient/runup_jacobian.h"
#include "transient/runup_tolerances.h"

namespace whirl {

class RunupProblem {
 public:
  // massless_mass: RunupOptions::massless_mass; atol, rtol: the [runup] tolerances;
  // omega_ref: the highest shaft speed, rad/s; perturbation: the seeding force;
  // massless_accuracy: MasslessBalance's accuracy; threads: RunupOptions::threads.
  RunupProblem(const Model& model, const SpeedProfile& profile, double massless_mass, double atol,
               double rtol, double omega_ref, const PerturbationSpec& perturbation = {},
               double massless_accuracy = MasslessBalance::kDefaultAccuracy, int threads = 1);

  const ReducedDae& dae() const { return dae_; }
  int size() const { return dae_.size(); }
  Eigen::VectorXd absolute_tolerances() const { return tolerances_.absolute(dae_); }
  double velocity_tolerance_frequency() const { return tolerances_.velocity_frequency(); }

  void pack(const ModelState& s, double* y, double* yp) const { dae_.pack(s, y, yp); }
  const ModelState& state_at(double t, const double* y) { return dae_.state_at(t, y); }
  std::string closed_bearing(double t, const double* y) { return dae_.closed_bearing(t, y); }

  void residual(double t, const double* y, const double* yp, double* res);
  // dF/dy + cj dF/dy' into jacobian_values() (on jacobian_pattern()).
  void jacobian(double t, double cj, const double* y);
  const SparseMatrix& jacobian_pattern() const { return jacobian_.pattern(); }
  const std::vector<double>& jacobian_values() const { return jacobian_.values(); }

  KnownBearingForces balanced_forces(double t, const double* y) { return massless_.balanced_forces(t, y); }
  const MasslessStatistics& massless_statistics() const { return massless_.statistics(); }

 private:
  ReducedDae dae_;
  RunupTolerances tolerances_;
  MasslessBalance massless_;
  RunupJacobian jacobian_;
};

}  // namespace whirl
