// Static condensation of algebraic ring speeds out of a LinearSystem (docs/design.md §4.7):
// a floating ring with J_R = 0 has a ring-angle DOF a without mass and without a stiffness
// column (the angle is frozen), so it enters only through its velocity, the ring speed w_a,
// whose row C_ab q_b' + C_aa w_a + K_ab q_b = 0 is algebraic. Substituting w_a gives the
// pencil of the other DOFs b, exactly (no approximation of the linear pencil):
//   M_bb,  C_bb - C_ba C_aa^-1 C_ab,  K_bb - C_ba C_aa^-1 K_ab,
// without the infinite eigenvalue of the algebraic row (whose round-off image passed as a
// real eigenvalue of either sign, |lambda| ~ 1e11 1/s) and the zero one of the free angle.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <vector>

#include "stability/linear_system.h"

namespace whirl {

class RingSpeedCondensation {
 public:
  // Condenses every ring-angle DOF of `full` whose mass row and column and stiffness column
  // are zero. Throws std::invalid_argument when their damping block C_aa (-dT/dw) is singular.
  explicit RingSpeedCondensation(const LinearSystem& full);

  bool empty() const { return algebraic_.empty(); }
  // The pencil to solve: the condensed one (speed_hz, mass, damping, stiffness only), or
  // `full` itself when there is nothing to condense.
  const LinearSystem& pencil(const LinearSystem& full) const { return empty() ? full : reduced_; }
  // The full position vector of an eigenpair (lambda, q_b) of the reduced pencil: the ring
  // angles are w_a / lambda (0 for lambda = 0).
  Eigen::VectorXcd expand(std::complex<double> lambda, const Eigen::VectorXcd& q_b) const;

 private:
  std::vector<int> algebraic_, kept_;  // full DOF indices; reduced DOF j is kept_[j]
  LinearSystem reduced_;
  // Ring speeds of an eigenvector: w_a = -(lambda C_ab + K_ab) q_b, rows pre-multiplied by C_aa^-1.
  Eigen::MatrixXd c_ab_, k_ab_;
  int full_size_ = 0;
};

}  // namespace whirl
