// The run-up DAE's residual and iteration matrix; see runup_problem.h.
#include "transient/runup_problem.h"

namespace whirl {

RunupProblem::RunupProblem(const Model& model, const SpeedProfile& profile, double massless_mass, double atol,
                           double rtol, double omega_ref, const PerturbationSpec& perturbation,
                           double massless_accuracy)
    : dae_(model, profile, massless_mass, perturbation),
      tolerances_(dae_, atol, rtol, omega_ref),
      massless_(dae_, tolerances_, massless_accuracy),
      rings_(dae_, tolerances_),
      jacobian_(dae_) {}

void RunupProblem::residual(double t, const double* y, const double* yp, double* res) {
  dae_.residual(t, y, yp, res);
  add_nested_rings(t, y, yp, res);
  if (massless_.empty()) return;
  const Eigen::VectorXd vz = massless_.solve(t, y);
  const std::vector<int>& z = dae_.massless();
  for (std::size_t a = 0; a < z.size(); ++a) {
    const int row = dae_.velocity_index(z[a]);
    res[row] = y[row] - vz(a);
  }
}

// The nested bearings see the massless velocities of y, not v*_Z: they act on no massless DOF.
void RunupProblem::add_nested_rings(double t, const double* y, const double* yp, double* res) {
  if (rings_.empty()) return;
  rings_.solve(t);
  const Model& model = dae_.model();
  for (std::size_t i = 0; i < rings_.size(); ++i) {
    const BearingPlacement& p = model.bearings[rings_.bearing(i)];
    for (std::size_t a = 0; a < p.dofs.size(); ++a) {
      const int k = dae_.free_index(p.dofs[a]);
      if (k >= 0) res[dae_.velocity_index(k)] -= rings_.loads(i).force(a);
    }
    const int row = dae_.ring_speed_index(rings_.ring(i)), angle = dae_.ring_angle_index(rings_.ring(i));
    res[row] = y[row] - rings_.speed(i);
    res[angle] = yp[angle] - rings_.speed(i);
  }
}

// At the nested rings' w* (the implicit function theorem's point) as at v*_Z.
void RunupProblem::jacobian(double t, double cj, const double* y) {
  dae_.external_loads(t, dae_.state_at(t, y));
  if (!massless_.empty()) massless_.solve(t, y);
  if (!rings_.empty()) rings_.solve(t);
  jacobian_.assemble(cj, dae_.state(), dae_.workspace());
  jacobian_.condense_massless(t);
  for (std::size_t i = 0; i < rings_.size(); ++i)
    rings_.set_slope(rings_.ring(i), jacobian_.ring_torque_slope(rings_.ring(i)));
}

}  // namespace whirl
