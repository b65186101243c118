// Static equilibrium of a Model at a shaft speed (docs/design.md §4.5): Newton on
//   F_b(q, 0, w, theta, Omega) + F_g - K q = 0   (rotor and ring positions, supports held),
//   T_k(q, w) = 0                                 (torque balance of every floating ring),
// with the Jacobian from Bearing::coefficients(); steps are held in a trust region (bearing
// DOFs move at most a quarter of the bearing's clearance) and damped (halved until the
// residual decreases and no film closes); a stalled Newton is accepted at the films' own
// accuracy (Bearing::resolution()). The shared load continuation (load_continuation.h) is
// the fallback when Newton from the initial guess fails; the message of a failure names the
// full load's last iterate and residual, and why (docs/numerics.md, "Load continuation and
// acceptance").
#pragma once

#include <string>

#include "model/model.h"
#include "stability/load_continuation.h"

namespace whirl {

struct EquilibriumOptions {
  // Accepted outright at |R_q|_inf / |F_g|_inf and a relative ring-speed step below this;
  // a stalled Newton is accepted at the films' accuracy (above), at most 1e-6.
  double tolerance = 1e-10;
  // Newton iterations per load level: from rest the turbocharger at 50 Hz (outer films at
  // |e|/c 0.97, Gumbel law) takes 66 in the trust region.
  int max_iterations = 100;
  int max_halvings = 30;     // step halvings per iteration
  LoadContinuationOptions continuation;  // the fallback's load levels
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
