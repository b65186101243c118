// RingSpeedCondensation: the algebraic ring speeds of massless rings condensed out of the
// linear pencil (ring_speed_condensation.h).
#include "stability/ring_speed_condensation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "rotor/sparse_triplets.h"

namespace whirl {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

bool zero_row_and_column(const Sparse& a, int dof) {
  for (int j = 0; j < a.outerSize(); ++j)
    for (Sparse::InnerIterator it(a, j); it; ++it)
      if ((it.row() == dof || it.col() == dof) && it.value() != 0.0) return false;
  return true;
}

bool zero_column(const Sparse& a, int dof) {
  for (Sparse::InnerIterator it(a, dof); it; ++it)
    if (it.value() != 0.0) return false;
  return true;
}

// The n x dofs.size() matrix selecting the given DOFs: P^T A P is A's sub-block.
Sparse selection(int n, const std::vector<int>& dofs) {
  Triplets t;
  for (size_t j = 0; j < dofs.size(); ++j) t.emplace_back(dofs[j], static_cast<int>(j), 1.0);
  Sparse p(n, static_cast<Eigen::Index>(dofs.size()));
  p.setFromTriplets(t.begin(), t.end());
  return p;
}

}  // namespace

RingSpeedCondensation::RingSpeedCondensation(const LinearSystem& full)
    : full_size_(static_cast<int>(full.mass.rows())) {
  for (int d : full.ring_angle_dofs)
    if (zero_row_and_column(full.mass, d) && zero_column(full.stiffness, d)) algebraic_.push_back(d);
  if (algebraic_.empty()) return;
  std::sort(algebraic_.begin(), algebraic_.end());
  for (int i = 0; i < full_size_; ++i)
    if (!std::binary_search(algebraic_.begin(), algebraic_.end(), i)) kept_.push_back(i);
  const Sparse pa = selection(full_size_, algebraic_), pb = selection(full_size_, kept_);
  const Eigen::MatrixXd c_aa = Eigen::MatrixXd(Sparse(pa.transpose() * full.damping * pa));
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(c_aa);
  if (lu.rank() < c_aa.rows())
    throw std::invalid_argument(
        "solve_modes: the ring-speed damping -dT/dw of the " + std::to_string(algebraic_.size()) +
        " rings without polar inertia is singular; expected a torque that changes with the ring "
        "speed");
  const Sparse c_aa_inv = Eigen::MatrixXd(lu.inverse()).sparseView();
  const Sparse c_ab = c_aa_inv * Sparse(pa.transpose() * full.damping * pb);
  const Sparse k_ab = c_aa_inv * Sparse(pa.transpose() * full.stiffness * pb);
  const Sparse c_ba = pb.transpose() * full.damping * pa;
  reduced_.speed_hz = full.speed_hz;
  reduced_.mass = pb.transpose() * full.mass * pb;
  reduced_.damping = Sparse(pb.transpose() * full.damping * pb) - c_ba * c_ab;
  reduced_.stiffness = Sparse(pb.transpose() * full.stiffness * pb) - c_ba * k_ab;
  c_ab_ = Eigen::MatrixXd(c_ab);
  k_ab_ = Eigen::MatrixXd(k_ab);
}

Eigen::VectorXcd RingSpeedCondensation::expand(std::complex<double> lambda,
                                               const Eigen::VectorXcd& q_b) const {
  if (empty()) return q_b;
  Eigen::VectorXcd q = Eigen::VectorXcd::Zero(full_size_);
  for (size_t j = 0; j < kept_.size(); ++j) q(kept_[j]) = q_b(static_cast<Eigen::Index>(j));
  if (lambda == 0.0) return q;
  const Eigen::VectorXcd w = -(lambda * c_ab_.cast<std::complex<double>>() +
                               k_ab_.cast<std::complex<double>>()) * q_b;
  for (size_t a = 0; a < algebraic_.size(); ++a) q(algebraic_[a]) = w(static_cast<Eigen::Index>(a)) / lambda;
  return q;
}

}  // namespace whirl
