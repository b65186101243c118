// Mode labels by where a mode shape's energy sits (issue #5; README): "ring whirl" (kinetic energy
// mostly in floating-ring DOFs), "bending" (potential energy mostly shaft strain, exchanged with
// the rotor's kinetic energy), and for the rest, whirl of the rotor in its films, "cylindrical"
// or "conical" by whether the two outermost journals move in phase or out of phase. The whirl
// direction (forward/backward) is a separate property (classify_whirl, modal_solver.h).
#pragma once

#include <Eigen/Core>
#include <complex>

#include "stability/linear_system.h"

namespace whirl {

enum class ModeLabel { kNone, kRingWhirl, kBending, kCylindrical, kConical };
const char* to_string(ModeLabel label);  // "ring whirl", "bending", ...; kNone: "none"

struct LabelOptions {
  // A share above this is "mostly": the ring's share of the kinetic energy, the shaft strain's
  // share of the potential energy.
  double majority = 0.5;
  // A bending mode also needs kinetic_to_strain above this: the shaft's strain energy must be
  // exchanged with the rotor's kinetic energy (an elastic vibration of its masses), not held
  // by film forces on journals that whirl in their films while the masses stay nearly still
  // (the 0.5X film modes of massless journals above the bending speed, which the paper,
  // Sec. 3.1, calls "a cylindrical rigid-body whirl mode"). For an undamped elastic mode
  // kinetic_to_strain >= 1 (the Rayleigh quotient; = 1 on rigid supports). In a Jeffcott
  // rotor with massless journals every in-phase mode has kinetic_to_strain = w_n^2 / |lambda|^2
  // (w_n = sqrt(k_shaft / m), the journals held) and the disk moves |q_d| = |q_j| /
  // |1 + lambda^2 / w_n^2|: 1/2 is |lambda| = sqrt(2) w_n, where an undamped whirl moves the
  // disk as much as the journals (derivation: tests/unit/stability_mode_labels_test.cc).
  double kinetic_to_strain = 0.5;
  // |cos| of the phase between the outermost journals' orbits that tells in phase from out of
  // phase; between (near 90 deg) the mode is neither cylindrical nor conical.
  double phase_cosine = 0.5;
};

// Energy shares of a mode (eigenvalue lambda, shape q: positions of the LinearSystem, complex
// amplitudes):
//   ring_kinetic = q_R^H M q_R / q^H M q          (q_R: q on the ring (y, z) DOFs only),
//   strain = V_s / (V_s + |V_o|),  V_s = Re q^H K_s q (K_s = system.strain_stiffness),
//            V_o = Re q^H (K - K_s) q             (films, supports, penalties, springs to ground),
//   kinetic_to_strain = |lambda|^2 q^H M q / V_s  (|lambda|: the undamped frequency, for which
//            a single damped oscillator has |lambda|^2 m = k exactly),
//   journal_phase = Re(x_a^H x_b) / (|x_a| |x_b|) of the first and last journal in
//            system.journal_pairs (cos of the phase between their orbits),
// ring angle DOFs excluded. A share is 0 where its denominator is 0 or the system lacks the
// data (no ring pairs, empty strain stiffness or V_s <= 0, fewer than two journals:
// journal_phase = 0).
struct ModeEnergy {
  double ring_kinetic = 0.0;
  double strain = 0.0;
  double kinetic_to_strain = 0.0;
  double journal_phase = 0.0;
};
ModeEnergy mode_energy(const Eigen::VectorXcd& shape, std::complex<double> eigenvalue,
                       const LinearSystem& system);

// In this order: ring whirl, bending (strain and kinetic_to_strain both above their
// thresholds), then cylindrical/conical; kNone where none applies.
ModeLabel label_mode(const Eigen::VectorXcd& shape, std::complex<double> eigenvalue,
                     const LinearSystem& system, const LabelOptions& options = {});

}  // namespace whirl
