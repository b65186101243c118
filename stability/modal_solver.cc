// solve_modes: input checks, choice of path, filtering and classification of the eigenpairs
// (rigid, penalty, whirl), selection of the lowest modes (modal_solver.h).
#include "stability/modal_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "stability/pencil_eigenpairs.h"
#include "stability/ring_speed_condensation.h"

namespace whirl {
namespace {

// A station contributes to the whirl sense only beyond this share of the total |Im(conj(y) z)|;
// below it in total (relative to the pair amplitudes) the orbit is a line: no whirl.
constexpr double kMixedShare = 0.01;
constexpr double kPlanarShare = 1e-6;

void check_index(int dof, int n, const char* what) {
  if (dof < 0 || dof >= n)
    throw std::invalid_argument(std::string("solve_modes: ") + what + " DOF " +
                                std::to_string(dof) + " out of range; expected 0 <= dof < " +
                                std::to_string(n));
}

void check_input(const LinearSystem& s, const ModalOptions& o) {
  const auto n = s.mass.rows();
  auto square = [n](const Eigen::SparseMatrix<double>& a, const char* name) {
    if (a.rows() != n || a.cols() != n)
      throw std::invalid_argument(std::string("solve_modes: ") + name + " is " +
                                  std::to_string(a.rows()) + "x" + std::to_string(a.cols()) +
                                  "; expected " + std::to_string(n) + "x" + std::to_string(n) +
                                  " like the mass matrix");
  };
  if (n < 1) throw std::invalid_argument("solve_modes: empty system; expected >= 1 DOF");
  square(s.mass, "mass");
  square(s.damping, "damping");
  square(s.stiffness, "stiffness");
  for (const auto& [y, z] : s.lateral_pairs) {
    check_index(y, static_cast<int>(n), "lateral_pairs");
    check_index(z, static_cast<int>(n), "lateral_pairs");
  }
  for (int d : s.penalty_dofs) check_index(d, static_cast<int>(n), "penalty_dofs");
  for (int d : s.ring_angle_dofs) check_index(d, static_cast<int>(n), "ring_angle_dofs");
  if (o.modes < 1)
    throw std::invalid_argument("solve_modes: modes = " + std::to_string(o.modes) +
                                "; expected >= 1");
  if (!(o.shift > 0.0) || !(o.rigid_tolerance >= 0.0) || !(o.infinite_ratio >= 0.0) ||
      !(o.tolerance > 0.0) || o.max_iterations < 1 || o.dense_max_dofs < 0 ||
      !(o.growth_tolerance >= 0.0 && o.growth_tolerance < 1.0))
    throw std::invalid_argument(
        "solve_modes: options out of range; expected shift > 0, rigid_tolerance >= 0, "
        "infinite_ratio >= 0, tolerance > 0, max_iterations >= 1, dense_max_dofs >= 0, "
        "0 <= growth_tolerance < 1");
}

Mode make_mode(std::complex<double> lambda, const Eigen::VectorXcd& q,
               const std::vector<std::pair<int, int>>& pairs, double growth_tolerance) {
  Mode mode;
  mode.eigenvalue = lambda;
  mode.frequency_hz = lambda.imag() / (2.0 * std::numbers::pi);
  mode.real_part = lambda.real();
  mode.growing = growth_margin(lambda, growth_tolerance) > 0.0;
  mode.damping_ratio = -lambda.real() / std::abs(lambda);
  mode.log_decrement = lambda.imag() > 0.0
                           ? -2.0 * std::numbers::pi * lambda.real() / lambda.imag()
                           : (lambda.real() < 0.0 ? 1.0 : -1.0) *
                                 std::numeric_limits<double>::infinity();
  Eigen::Index k = 0;
  q.cwiseAbs().maxCoeff(&k);
  mode.shape = q / q.norm() * (std::conj(q(k)) / std::abs(q(k)));
  mode.whirl = lambda.imag() > 0.0 ? classify_whirl(mode.shape, pairs) : Whirl::kNone;
  return mode;
}

// Diagonal strain-energy share of the penalty DOFs: K_ii |q_i|^2 summed over them.
double penalty_share(const Eigen::VectorXcd& q, const Eigen::VectorXd& k_diag,
                     const std::vector<int>& penalty_dofs) {
  const double total = k_diag.cwiseAbs().dot(q.cwiseAbs2());
  if (!(total > 0.0)) return 0.0;
  double on_penalty = 0.0;
  for (int d : penalty_dofs) on_penalty += std::abs(k_diag(d)) * std::norm(q(d));
  return on_penalty / total;
}

bool by_frequency(const Mode& a, const Mode& b) {
  if (a.frequency_hz != b.frequency_hz) return a.frequency_hz < b.frequency_hz;
  return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
}

// Filters and classifies the eigenpairs into result; returns the largest |lambda| selected.
double select_modes(const PencilEigenpairs& pe, const LinearSystem& s, const ModalOptions& o,
                    ModalResult& result) {
  const Eigen::VectorXd k_diag = Eigen::VectorXd(s.stiffness.diagonal());
  std::vector<Mode> structural, penalty;
  result.rigid_filtered = 0;
  for (Eigen::Index i = 0; i < pe.values.size(); ++i) {
    const std::complex<double> lambda = pe.values(i);
    if (lambda.imag() < 0.0) continue;  // the conjugate (Im > 0) member represents the pair
    if (std::abs(lambda) <= o.rigid_tolerance) {
      ++result.rigid_filtered;
      continue;
    }
    Mode mode = make_mode(lambda, pe.shapes.col(i), s.lateral_pairs, o.growth_tolerance);
    if (!s.penalty_dofs.empty() &&
        penalty_share(mode.shape, k_diag, s.penalty_dofs) > o.penalty_energy_fraction)
      penalty.push_back(std::move(mode));
    else
      structural.push_back(std::move(mode));
  }
  auto by_modulus = [](const Mode& a, const Mode& b) {
    return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
  };
  std::sort(structural.begin(), structural.end(), by_modulus);
  if (structural.size() > static_cast<size_t>(o.modes)) structural.resize(o.modes);
  const double top = structural.empty() ? 0.0 : std::abs(structural.back().eigenvalue);
  std::erase_if(penalty, [top](const Mode& m) { return std::abs(m.eigenvalue) > top; });
  std::sort(structural.begin(), structural.end(), by_frequency);
  // An overdamped mode (real eigenvalue) has no whirl orbit to label.
  for (Mode& m : structural)
    if (m.frequency_hz > 0.0) m.label = label_mode(m.shape, m.eigenvalue, s);
  std::sort(penalty.begin(), penalty.end(), by_frequency);
  result.modes = std::move(structural);
  result.penalty_modes = std::move(penalty);
  return top;
}

// The eigenvectors of the condensed pencil with the ring angles restored (full DOF count).
Eigen::MatrixXcd expanded_shapes(const RingSpeedCondensation& c, const PencilEigenpairs& pe) {
  Eigen::MatrixXcd full;
  for (Eigen::Index j = 0; j < pe.values.size(); ++j) {
    const Eigen::VectorXcd q = c.expand(pe.values(j), pe.shapes.col(j));
    if (j == 0) full.resize(q.size(), pe.values.size());
    full.col(j) = q;
  }
  return full;
}

}  // namespace

const char* to_string(Whirl w) {
  switch (w) {
    case Whirl::kForward: return "forward";
    case Whirl::kBackward: return "backward";
    case Whirl::kMixed: return "mixed";
    case Whirl::kNone: return "none";
  }
  return "none";
}

const char* to_string(ModalStatus s) {
  switch (s) {
    case ModalStatus::kOk: return "ok";
    case ModalStatus::kNotConverged: return "not converged";
    case ModalStatus::kNumericalIssue: return "numerical issue";
    case ModalStatus::kSingularShift: return "singular shift";
    case ModalStatus::kIncomplete: return "incomplete";
  }
  return "unknown";
}

bool ModalResult::stable() const {
  return std::none_of(modes.begin(), modes.end(), [](const Mode& m) { return m.growing; });
}

double growth_margin(std::complex<double> lambda, double growth_tolerance) {
  return lambda.real() - growth_tolerance * std::abs(lambda);
}

Whirl classify_whirl(const Eigen::VectorXcd& shape,
                     const std::vector<std::pair<int, int>>& pairs) {
  double forward = 0.0, backward = 0.0, amplitude = 0.0;
  for (const auto& [y, z] : pairs) {
    const double s = (std::conj(shape(y)) * shape(z)).imag();
    (s < 0.0 ? forward : backward) += std::abs(s);
    amplitude += std::norm(shape(y)) + std::norm(shape(z));
  }
  const double total = forward + backward;
  if (!(total > kPlanarShare * amplitude)) return Whirl::kNone;
  if (backward <= kMixedShare * total) return Whirl::kForward;
  if (forward <= kMixedShare * total) return Whirl::kBackward;
  return Whirl::kMixed;
}

ModalResult solve_modes(const LinearSystem& system, const ModalOptions& options) {
  check_input(system, options);
  ModalResult result;
  result.speed_hz = system.speed_hz;
  result.near_contact = system.near_contact;
  // Algebraic ring speeds (J_R = 0) are condensed out before either path (design §4.7).
  const RingSpeedCondensation condensation(system);
  const LinearSystem& pencil = condensation.pencil(system);
  const auto solve_full = [&](PencilEigenpairs pe) {
    if (!condensation.empty()) pe.shapes = expanded_shapes(condensation, pe);
    return pe;
  };
  const int n = static_cast<int>(pencil.mass.rows());
  // Spectra needs nev <= 2n - 2 and room for the requested pairs; tiny systems go dense.
  const int first_count = 2 * options.modes + static_cast<int>(system.ring_angle_dofs.size()) + 4;
  const bool dense = options.method == ModalMethod::kDense ||
                     (options.method == ModalMethod::kAuto && n <= options.dense_max_dofs) ||
                     first_count > 2 * n - 2;
  if (dense) {
    result.method = ModalMethod::kDense;
    const PencilEigenpairs pe = solve_full(dense_eigenpairs(pencil, options));
    result.status = pe.status;
    result.message = pe.message;
    select_modes(pe, system, options, result);
    return result;
  }
  result.method = ModalMethod::kSparse;
  // Ask for more eigenvalues until the selected ones lie inside the radius where the
  // Arnoldi result is provably complete (penalty and rigid modes take slots too).
  for (int count = first_count;; count = std::min(2 * count, 2 * n - 2)) {
    const PencilEigenpairs pe = solve_full(sparse_eigenpairs(pencil, options, count));
    result.status = pe.status;
    result.message = pe.message;
    const double top = select_modes(pe, system, options, result);
    if (!result.ok()) return result;
    const bool complete = static_cast<int>(result.modes.size()) == options.modes &&
                          top <= pe.complete_radius;
    if (complete) return result;
    if (count >= 2 * n - 2) {
      result.status = ModalStatus::kIncomplete;
      result.message = "sparse modal solution: " + std::to_string(result.modes.size()) +
                       " modes found, of which the highest (|lambda| = " + std::to_string(top) +
                       " 1/s) lies outside the proven radius " +
                       std::to_string(pe.complete_radius) + " 1/s with " +
                       std::to_string(count) + " eigenvalues";
      return result;
    }
  }
}

}  // namespace whirl
