// Static equilibrium of a Model at a shaft speed (docs/design.md §4.5): Newton on
//   F_b(q, 0, w, theta, Omega) + F_g - K q = 0   (rotor and ring positions, supports held),
//   T_k(q, w) = 0                                 (torque balance of every floating ring),
// with the Jacobian from Bearing::coefficients(); steps are damped (halved until the
// residual decreases and no film closes), and a continuation in the static load (levels
// halved where one fails) is the fallback when Newton from the initial guess fails; the
// message of a failure names the full load's last iterate and residual, and why.
#pragma once

#include <string>

#include "model/model.h"

namespace whirl {

struct EquilibriumOptions {
  double tolerance = 1e-10;  // on |R_q|_inf / |F_g|_inf, and on the relative Newton step
  // Accepted when no damped step helps any more (the film solves' noise floor, ~1e-8) and
  // both the relative force residual and the relative ring-speed step are below this.
  double stagnation_tolerance = 1e-6;
  int max_iterations = 60;   // Newton iterations per load level
  int max_halvings = 30;     // step halvings per iteration
  int load_steps = 10;       // load levels of the continuation fallback (before halving)
  double ring_speed_guess = 0.3;  // initial ring speed / shaft speed
};

struct EquilibriumResult {
  ModelState state;        // positions, zero velocities, ring speeds; shaft speed set
  bool converged = false;
  int iterations = 0;      // Newton iterations in all
  double residual = 0.0;   // final |R_q|_inf, N
  std::string message;     // what failed and where (speed, bearing) when not converged
};

// shaft_speed in rad/s; `initial` (if given) is the starting guess, else the rest state.
EquilibriumResult solve_equilibrium(const Model& model, double shaft_speed,
                                    ModelWorkspace& workspace,
                                    const EquilibriumOptions& options = {},
                                    const ModelState* initial = nullptr);

}  // namespace whirl
