// Energy shares of a mode shape and the label they give (mode_labels.h).
#include "stability/mode_labels.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace whirl {
namespace {

// Re(a^H A b) for a sparse A.
double quadratic_form(const Eigen::VectorXcd& a, const Eigen::SparseMatrix<double>& m,
                      const Eigen::VectorXcd& b) {
  return a.dot(m.cast<std::complex<double>>() * b).real();
}

}  // namespace

const char* to_string(ModeLabel label) {
  switch (label) {
    case ModeLabel::kNone: return "none";
    case ModeLabel::kRingWhirl: return "ring whirl";
    case ModeLabel::kBending: return "bending";
    case ModeLabel::kCylindrical: return "cylindrical";
    case ModeLabel::kConical: return "conical";
  }
  return "none";
}

ModeEnergy mode_energy(const Eigen::VectorXcd& shape, std::complex<double> eigenvalue,
                       const LinearSystem& system) {
  const auto n = system.mass.rows();
  if (shape.size() != n)
    throw std::invalid_argument("mode_energy: shape has " + std::to_string(shape.size()) +
                                " entries; expected " + std::to_string(n) + " (system DOFs)");
  // Ring angles are rotations with the ring speed as velocity, not lateral motion.
  Eigen::VectorXcd q = shape;
  for (int d : system.ring_angle_dofs) q(d) = 0.0;

  ModeEnergy e;
  const double kinetic = quadratic_form(q, system.mass, q);
  if (!system.ring_pairs.empty() && kinetic > 0.0) {
    Eigen::VectorXcd ring = Eigen::VectorXcd::Zero(n);
    for (const auto& [y, z] : system.ring_pairs) {
      ring(y) = q(y);
      ring(z) = q(z);
    }
    e.ring_kinetic = quadratic_form(ring, system.mass, ring) / kinetic;
  }
  if (system.strain_stiffness.rows() == n) {
    const double strain = quadratic_form(q, system.strain_stiffness, q);
    const double other = std::abs(quadratic_form(q, system.stiffness, q) - strain);
    if (strain + other > 0.0) e.strain = strain / (strain + other);
    if (strain > 0.0) e.kinetic_to_strain = std::norm(eigenvalue) * kinetic / strain;
  }
  if (system.journal_pairs.size() >= 2) {
    const auto& [ya, za] = system.journal_pairs.front();
    const auto& [yb, zb] = system.journal_pairs.back();
    const Eigen::Vector2cd a(q(ya), q(za)), b(q(yb), q(zb));
    const double norms = a.norm() * b.norm();
    if (norms > 0.0) e.journal_phase = a.dot(b).real() / norms;
  }
  return e;
}

ModeLabel label_mode(const Eigen::VectorXcd& shape, std::complex<double> eigenvalue,
                     const LinearSystem& system, const LabelOptions& options) {
  const ModeEnergy e = mode_energy(shape, eigenvalue, system);
  if (e.ring_kinetic > options.majority) return ModeLabel::kRingWhirl;
  if (e.strain > options.majority && e.kinetic_to_strain > options.kinetic_to_strain)
    return ModeLabel::kBending;
  if (e.journal_phase >= options.phase_cosine) return ModeLabel::kCylindrical;
  if (e.journal_phase <= -options.phase_cosine) return ModeLabel::kConical;
  return ModeLabel::kNone;
}

}  // namespace whirl
