// Absolute tolerances of the run-up; see runup_tolerances.h.
#include "transient/runup_tolerances.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace whirl {
namespace {

// The shortest distance between shaft nodes (infinite with fewer than two).
double shortest_shaft_element(const RotorModel& rotor) {
  std::vector<double> shaft_x;
  for (const RotorNode& node : rotor.nodes)
    if (node.has_rotation) shaft_x.push_back(node.x);
  std::sort(shaft_x.begin(), shaft_x.end());
  double length = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < shaft_x.size(); ++i)
    if (shaft_x[i] > shaft_x[i - 1]) length = std::min(length, shaft_x[i] - shaft_x[i - 1]);
  return length;
}

Eigen::MatrixXd block(const Eigen::MatrixXd& x, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd b(rows.size(), cols.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) b(i, j) = x(rows[i], cols[j]);
  return b;
}

}  // namespace

// A rotation error d theta moves the neighbouring node by l d theta, hence atol / l. The
// film DOFs keep omega_ref: the film sees their velocities through its squeeze term, which
// a velocity error dv perturbs as much as a position error dv / Omega (bearing.h).
RunupTolerances::RunupTolerances(const ReducedDae& dae, double atol, double rtol, double omega_ref)
    : rtol_(rtol), omega_ref_(omega_ref) {
  const Model& model = dae.model();
  const double length = shortest_shaft_element(model.rotor);
  position_.setConstant(dae.num_free(), atol);
  for (const RotorNode& node : model.rotor.nodes)
    if (node.has_rotation && std::isfinite(length))
      for (int rotation = 2; rotation < 4; ++rotation) {
        const int k = dae.free_index(node.first_dof + rotation);
        if (k >= 0) position_(k) = atol / length;
      }
  velocity_frequency_ = std::max(omega_ref, highest_natural_frequency(dae.physical_mass(), dae.stiffness()));
  velocity_ = velocity_frequency_ * position_;
  for (const BearingPlacement& p : model.bearings)
    if (!p.bearing->clearances().empty())
      for (int dof : p.dofs)
        if (dae.free_index(dof) >= 0) velocity_(dae.free_index(dof)) = omega_ref * position_(dae.free_index(dof));
}

Eigen::VectorXd RunupTolerances::absolute(const ReducedDae& dae) const {
  const int nf = dae.num_free(), nr = dae.num_rings();
  Eigen::VectorXd a(dae.size());
  a.segment(dae.position_index(0), nf) = position_;
  a.segment(dae.velocity_index(0), nf) = velocity_;
  a.segment(dae.ring_speed_index(0), nr).setConstant(rtol_ * omega_ref_);
  a.segment(dae.ring_angle_index(0), nr).setConstant(rtol_ * omega_ref_ * 1.0);
  return a;
}

// K_zz is singular when a massless DOF has no structural stiffness of its own (a journal
// held by its film only); K symmetric positive semidefinite then has K_mz v = 0 for every
// null vector v of K_zz, so the pseudo-inverse condenses exactly. Throws when K_mz does
// not vanish there (K not semidefinite: no static condensation exists).
double highest_natural_frequency(const SparseMatrix& mass, const SparseMatrix& stiffness) {
  const std::vector<int> z = zero_mass_rows(mass);
  std::vector<int> m;
  for (int k = 0; k < mass.rows(); ++k)
    if (!std::binary_search(z.begin(), z.end(), k)) m.push_back(k);
  if (m.empty()) return 0.0;
  const Eigen::MatrixXd kd(stiffness), md(mass);
  Eigen::MatrixXd k = block(kd, m, m);
  if (!z.empty()) {
    const Eigen::MatrixXd kzz = block(kd, z, z), kmz = block(kd, m, z);
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(kzz);
    if (cod.rank() < kzz.rows()) {
      // Null vectors of K_zz: the last columns of Z^T in the decomposition K P = Q T Z.
      const Eigen::MatrixXd null = cod.matrixZ().transpose().rightCols(kzz.rows() - cod.rank());
      const double coupling = (kmz * null).cwiseAbs().maxCoeff();
      if (coupling > 1e-9 * kd.cwiseAbs().maxCoeff())
        throw std::runtime_error(fmt::format(
            "run-up tolerances: the stiffness block of the {} massless DOFs is singular (rank {}) "
            "and couples to the DOFs with mass there ({:.3g} against max |K| = {:.3g}); no static "
            "condensation exists", z.size(), cod.rank(), coupling, kd.cwiseAbs().maxCoeff()));
    }
    k -= kmz * cod.solve(kmz.transpose());
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, block(md, m, m), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success)
    throw std::runtime_error("run-up tolerances: the undamped structure's eigenvalues failed");
  return std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
}

}  // namespace whirl
