// linearize(): the LinearSystem of a Model about an operating point (docs/design.md §4.6,
// paper Sec. 2.3): structural M, D + Omega G, K, plus the bearing coefficients
// (F = F0 - K dq - C dq', Bearing::coefficients) scattered onto their global DOFs, with
// every kinematic constraint (rotor supports) replaced by a penalty spring, and the data of
// the mode labels (strain stiffness, journal and ring DOF pairs, linear_system.h).
// DOFs: the model's positions q, then one angle per floating ring whose velocity is the ring
// speed: its row is the linearized torque balance J_R w' = T (mass J_R, possibly 0;
// damping -dT/dw), its column carries -dF/dw; the angle is frozen (no -dF/dtheta).
#pragma once

#include "model/model.h"
#include "stability/bearing_analysis.h"
#include "stability/linear_system.h"

namespace whirl {

struct LinearizeOptions {
  double penalty_stiffness = 1e12;  // N/m, CaseSpec::campbell.penalty_stiffness
  // Films thinner than (1 - this) of their clearance go to LinearSystem::near_contact.
  double max_eccentricity_ratio = kContactEccentricityRatio;
};

// state.shaft_speed (rad/s) sets Omega; speed_hz of the result is Omega / 2 pi.
// Throws std::invalid_argument for a state of the wrong size or a penalty <= 0; film
// errors (FilmClosedError) from the bearings propagate.
LinearSystem linearize(const Model& model, const ModelState& state, ModelWorkspace& workspace,
                       const LinearizeOptions& options = {});

}  // namespace whirl
