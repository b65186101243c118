// The run-up DAE's residual and iteration matrix; see runup_problem.h.
#include "transient/runup_problem.h"

namespace whirl {

RunupProblem::RunupProblem(const Model& model, const SpeedProfile& profile, double massless_mass, double atol,
                           double rtol, double omega_ref, const PerturbationSpec& perturbation,
                           double massless_accuracy, int threads)
    : dae_(model, profile, massless_mass, perturbation, threads),
      tolerances_(dae_, atol, rtol, omega_ref),
      massless_(dae_, tolerances_, massless_accuracy),
      jacobian_(dae_) {}

void RunupProblem::residual(double t, const double* y, const double* yp, double* res) {
  dae_.residual(t, y, yp, res);
  if (massless_.empty()) return;
  const Eigen::VectorXd vz = massless_.solve(t, y);
  const std::vector<int>& z = dae_.massless();
  for (std::size_t a = 0; a < z.size(); ++a) {
    const int row = dae_.velocity_index(z[a]);
    res[row] = y[row] - vz(a);
  }
}

void RunupProblem::jacobian(double t, double cj, const double* y) {
  dae_.external_loads(t, dae_.state_at(t, y));
  if (!massless_.empty()) massless_.solve(t, y);
  jacobian_.assemble(cj, dae_.state(), dae_.workspace(), dae_.team());
  jacobian_.condense_massless(t);
}

}  // namespace whirl
