// LinearSystem: the linearized equations M q'' + C q' + K q = 0 at one speed (paper eq. 2),
// the input of the eigen-solution. Built from a Model by linearize() (stability/linearize.h).
#pragma once

#include <Eigen/SparseCore>
#include <string>
#include <utility>
#include <vector>

namespace whirl {

struct LinearSystem {
  double speed_hz = 0.0;
  Eigen::SparseMatrix<double> mass, damping, stiffness;  // damping includes Omega G
  // (y, z) DOF pairs used to tell forward from backward whirl.
  std::vector<std::pair<int, int>> lateral_pairs;
  // DOFs held by penalty springs (replaced constraints): modes living there are filtered.
  std::vector<int> penalty_dofs;
  // Ring angles enter as DOFs whose velocity is the ring speed: M holds J_R (0 allowed:
  // the ring-speed equation is then algebraic), C holds -dT/dw; the angle itself is frozen
  // at the operating point (linearize.cc says why), so its K column is zero.
  std::vector<int> ring_angle_dofs;
  // For mode labels (stability/mode_labels.h), where a mode's energy sits: the stiffness of the
  // rotor's own elastic elements (beams, springs between nodes; no supports, springs to
  // ground or films), whose quadratic form is the shaft's strain energy (empty: unknown); the
  // journal (y, z) of every bearing in axial order; the (y, z) of every floating ring.
  Eigen::SparseMatrix<double> strain_stiffness;
  std::vector<std::pair<int, int>> journal_pairs;
  std::vector<std::pair<int, int>> ring_pairs;
  // The films of the operating point at the contact limit (thinner than (1 - 0.99) c, where
  // `whirl bearing` fails with eccentricity_limit), one line each: linearized, but flagged.
  std::vector<std::string> near_contact;
};

}  // namespace whirl
