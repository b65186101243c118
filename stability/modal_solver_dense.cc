// Dense path of the modal solution: static condensation of algebraic DOFs, then
// Eigen::EigenSolver on the explicit shift-inverted first-order matrix (modal_solver.h).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "stability/pencil_eigenpairs.h"

namespace whirl {
namespace {

// Shifts tried in turn (times options.shift) when K + sigma C + sigma^2 M is singular.
constexpr double kShiftFactors[] = {1.0, 1.37, 0.61};
// Reciprocal condition number below which a shifted matrix counts as singular.
constexpr double kMinRcond = 1e-13;
// Entries below this fraction of the largest entry of M (or C) count as zero.
constexpr double kZeroEntry = 1e-14;

// DOFs whose rows and columns of M and C vanish: K_aa q_a + K_ab q_b = 0 is algebraic.
std::vector<int> algebraic_dofs(const Eigen::MatrixXd& m, const Eigen::MatrixXd& c) {
  const double m_zero = kZeroEntry * m.cwiseAbs().maxCoeff();
  const double c_zero = kZeroEntry * c.cwiseAbs().maxCoeff();
  std::vector<int> dofs;
  for (int i = 0; i < m.rows(); ++i) {
    const bool massless = m.row(i).cwiseAbs().maxCoeff() <= m_zero &&
                          m.col(i).cwiseAbs().maxCoeff() <= m_zero;
    const bool undamped = c.row(i).cwiseAbs().maxCoeff() <= c_zero &&
                          c.col(i).cwiseAbs().maxCoeff() <= c_zero;
    if (massless && undamped) dofs.push_back(i);
  }
  return dofs;
}

// The pencil with the algebraic DOFs condensed out: q = recover q_b.
struct CondensedPencil {
  Eigen::MatrixXd m, c, k, recover;
};

// Condensation q = R q_b: removes the defective infinite eigenvalues of undamped
// massless DOFs, whose perturbed mu ~ sqrt(eps) would otherwise look finite. False when the
// algebraic block K_aa is singular.
bool condense(const LinearSystem& system, CondensedPencil& out, int& algebraic_count) {
  const Eigen::MatrixXd m_full(system.mass), c_full(system.damping), k_full(system.stiffness);
  const int n = static_cast<int>(m_full.rows());
  std::vector<int> alg = algebraic_dofs(m_full, c_full);
  std::vector<int> kept;
  std::vector<bool> is_alg(n, false);
  for (int i : alg) is_alg[i] = true;
  for (int i = 0; i < n; ++i)
    if (!is_alg[i]) kept.push_back(i);
  const int na = static_cast<int>(alg.size()), nb = static_cast<int>(kept.size());
  algebraic_count = na;
  out.recover = Eigen::MatrixXd::Zero(n, nb);
  for (int j = 0; j < nb; ++j) out.recover(kept[j], j) = 1.0;
  out.m = m_full(kept, kept);
  out.c = c_full(kept, kept);
  out.k = k_full(kept, kept);
  if (na == 0) return true;
  const Eigen::FullPivLU<Eigen::MatrixXd> kaa(k_full(alg, alg));
  if (kaa.rank() < na) return false;
  const Eigen::MatrixXd r_a = -kaa.solve(k_full(alg, kept));
  out.recover(alg, Eigen::all) = r_a;
  out.k += k_full(kept, alg) * r_a;
  return true;
}

// The shift-inverted first-order matrix S = (A - sigma B)^-1 B of the condensed pencil, or
// false when K + sigma C + sigma^2 M is singular at this shift.
bool shift_inverted(const CondensedPencil& p, double sigma, Eigen::MatrixXd& s) {
  const int nb = static_cast<int>(p.m.rows());
  // Columns scaled to a unit largest entry, so that rcond judges the rank and not the units
  // of the DOFs (a ring angle's column, rad against N m, can be 1e-14 of a lateral one in
  // N/m); partial pivoting picks the same pivots either way.
  const Eigen::MatrixXd shifted = p.k + sigma * p.c + sigma * sigma * p.m;
  const Eigen::VectorXd column_max = shifted.cwiseAbs().colwise().maxCoeff().transpose();
  if (!(column_max.minCoeff() > 0.0)) return false;
  const Eigen::VectorXd scale = column_max.cwiseInverse();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(shifted * scale.asDiagonal());
  if (!(lu.rcond() > kMinRcond)) return false;
  const auto solve = [&](const Eigen::MatrixXd& x) -> Eigen::MatrixXd {
    return scale.asDiagonal() * lu.solve(x);
  };
  // S in blocks (derivation: modal_solver_sparse.cc, perform_op).
  s.resize(2 * nb, 2 * nb);
  s.topLeftCorner(nb, nb) = -solve(p.c + sigma * p.m);
  s.topRightCorner(nb, nb) = -solve(p.m);
  s.bottomLeftCorner(nb, nb) = Eigen::MatrixXd::Identity(nb, nb) + sigma * s.topLeftCorner(nb, nb);
  s.bottomRightCorner(nb, nb) = sigma * s.topRightCorner(nb, nb);
  // Similarity diag(I, d I) balancing the off-diagonal blocks (EigenSolver does not
  // balance); it leaves the position part of the eigenvectors unchanged.
  const double n12 = s.topRightCorner(nb, nb).norm(), n21 = s.bottomLeftCorner(nb, nb).norm();
  if (n12 > 0.0 && n21 > 0.0) {
    const double d = std::sqrt(n21 / n12);
    s.topRightCorner(nb, nb) *= d;
    s.bottomLeftCorner(nb, nb) /= d;
  }
  return true;
}

}  // namespace

PencilEigenpairs dense_eigenpairs(const LinearSystem& system, const ModalOptions& options) {
  PencilEigenpairs out;
  CondensedPencil pencil;
  int na = 0;
  if (!condense(system, pencil, na)) {
    out.status = ModalStatus::kSingularShift;
    out.message = "dense modal solution: the stiffness block of the " + std::to_string(na) +
                  " massless undamped DOFs is singular (a DOF without mass, damping and "
                  "stiffness)";
    return out;
  }
  const int nb = static_cast<int>(pencil.m.rows());
  if (nb == 0) return out;

  for (double factor : kShiftFactors) {
    const double sigma = -options.shift * factor;
    Eigen::MatrixXd s;
    if (!shift_inverted(pencil, sigma, s)) continue;
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(s, true);
    if (eig.info() != Eigen::Success) {
      out.status = ModalStatus::kNumericalIssue;
      out.message = "dense modal solution: Eigen::EigenSolver did not converge (QR iteration "
                    "on the " + std::to_string(2 * nb) + "-square shift-inverted matrix)";
      return out;
    }
    const Eigen::VectorXcd& mu = eig.eigenvalues();
    const double mu_max = mu.cwiseAbs().maxCoeff();
    std::vector<int> finite;
    for (int i = 0; i < mu.size(); ++i)
      if (std::abs(mu(i)) > options.infinite_ratio * mu_max) finite.push_back(i);
    out.values.resize(static_cast<Eigen::Index>(finite.size()));
    out.shapes.resize(pencil.recover.rows(), static_cast<Eigen::Index>(finite.size()));
    const Eigen::MatrixXcd vectors = eig.eigenvectors();
    for (size_t j = 0; j < finite.size(); ++j) {
      out.values(j) = sigma + 1.0 / mu(finite[j]);
      out.shapes.col(j) =
          pencil.recover.cast<std::complex<double>>() * vectors.col(finite[j]).head(nb);
    }
    return out;
  }
  out.status = ModalStatus::kSingularShift;
  out.message = "dense modal solution: K + sigma C + sigma^2 M is singular at sigma = -" +
                std::to_string(options.shift) + " rad/s and the alternative shifts";
  return out;
}

}  // namespace whirl
