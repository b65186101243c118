// Modal solution of a LinearSystem: the eigenvalues and mode shapes of
//   M q'' + C q' + K q = 0   in first-order form   A z = lambda B z,  z = [q; q'],
//   A = [[0, I], [-K, -C]],  B = [[I, 0], [0, M]]   (M may be singular: massless DOFs).
// Both paths solve the shift-inverted problem S x = mu x, S = (A - sigma B)^-1 B,
// lambda = sigma + 1/mu, with a real shift sigma < 0 near the origin: infinite eigenvalues
// (singular B) map to mu = 0 and are never near the top of the spectrum of S.
// - dense: S formed explicitly and solved by Eigen::EigenSolver (all eigenvalues); massless
//   and undamped DOFs (purely algebraic rows) are condensed out first, because they give
//   defective infinite eigenvalues whose perturbed mu ~ sqrt(eps) would pass as finite.
// - sparse: Spectra's Arnoldi solver on S with a sparse LU of K + sigma C + sigma^2 M
//   (factored once per shift), for the eigenvalues nearest the shift.
// "Lowest" modes are the ones with the smallest |lambda| (undamped natural frequency order),
// the set shift-invert at the origin finds with a guarantee; they are returned sorted by
// damped frequency Im(lambda)/2pi.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "stability/linear_system.h"
#include "stability/mode_labels.h"

namespace whirl {

enum class ModalMethod { kAuto, kDense, kSparse };

// Direction of whirl at the lateral stations (docs/design.md §2: the rotor spins from +y toward +z).
// kNone: a real (overdamped) eigenvalue has no whirl.
enum class Whirl { kForward, kBackward, kMixed, kNone };
const char* to_string(Whirl w);

enum class ModalStatus {
  kOk,
  kNotConverged,    // Spectra: CompInfo::NotConverging (modes holds the converged ones)
  kNumericalIssue,  // Spectra: CompInfo::NumericalIssue, Eigen EigenSolver failure
  kSingularShift,   // K + sigma C + sigma^2 M singular at every shift tried
  kIncomplete       // the sparse path could not prove it has the lowest modes
};
const char* to_string(ModalStatus s);

struct ModalOptions {
  int modes = 8;  // number of lowest modes returned (conjugate pairs count once)
  ModalMethod method = ModalMethod::kAuto;
  // kAuto uses the dense path up to this many DOFs, where dense and Spectra take about the
  // same time (docs/numerics.md, "Modal solver: dense up to 20 DOFs").
  int dense_max_dofs = 20;
  // sigma = -shift, rad/s: below the frequencies of rotors of interest, and not 0 so that
  // rigid ring angles (zero eigenvalues) do not make the shifted matrix singular.
  double shift = 1.0;
  // |lambda| below this (rad/s) is a rigid-body zero eigenvalue (free ring angle): filtered.
  double rigid_tolerance = 1e-6;
  // |mu| below infinite_ratio * max|mu| is an infinite eigenvalue (massless DOFs): filtered.
  double infinite_ratio = 1e-12;
  // Modes with more than this fraction of their (diagonal) strain energy on penalty DOFs are
  // penalty modes, reported separately.
  double penalty_energy_fraction = 0.5;
  // Spectra convergence tolerance (relative, on mu) and iteration limit.
  double tolerance = 1e-10;
  int max_iterations = 1000;
  // A mode grows (is unstable) when Re(lambda) > growth_tolerance |lambda|, a damping ratio
  // below -1e-8: 100 x `tolerance`, the sparse path's relative accuracy, so that round-off on
  // undamped modes (measured up to 6e-11 |lambda|) is neutral (docs/numerics.md, "Stability
  // decision: a scale-aware threshold").
  double growth_tolerance = 1e-8;
};

struct Mode {
  std::complex<double> eigenvalue;  // lambda, 1/s (Im >= 0 member of a conjugate pair)
  double frequency_hz = 0.0;        // Im(lambda) / 2 pi; 0 for an overdamped mode
  double real_part = 0.0;           // Re(lambda), 1/s
  double damping_ratio = 0.0;       // -Re / |lambda|
  double log_decrement = 0.0;       // -2 pi Re / Im; +-infinity for an overdamped mode
  Whirl whirl = Whirl::kNone;
  bool growing = false;             // growth_margin(eigenvalue, growth_tolerance) > 0
  // By where the energy sits (mode_labels.h); kNone for an overdamped mode.
  ModeLabel label = ModeLabel::kNone;
  // Position part of the eigenvector, unit 2-norm, largest component real positive.
  Eigen::VectorXcd shape;
};

struct ModalResult {
  double speed_hz = 0.0;
  std::vector<Mode> modes;          // the `modes` lowest, sorted by frequency_hz
  // Penalty modes within the frequency range of `modes`: a penalty stiffness that is too low.
  std::vector<Mode> penalty_modes;
  int rigid_filtered = 0;           // rigid-body zero eigenvalues dropped
  ModalMethod method = ModalMethod::kDense;  // the path used
  ModalStatus status = ModalStatus::kOk;
  std::string message;              // empty when kOk
  std::vector<std::string> near_contact;  // LinearSystem::near_contact of the system solved
  bool ok() const { return status == ModalStatus::kOk; }
  bool stable() const;              // no reported mode is growing
};

// Re(lambda) - growth_tolerance |lambda|, > 0 for a growing (unstable) mode: the one
// stability test of modes, campbell, screen and cycles (ModalOptions::growth_tolerance).
double growth_margin(std::complex<double> lambda, double growth_tolerance);

// Throws std::invalid_argument for inconsistent matrices or options (naming what and the sizes).
ModalResult solve_modes(const LinearSystem& system, const ModalOptions& options = {});

// Whirl of a mode shape with eigenvalue of positive imaginary part: for each (y, z) pair,
// Im(conj(y) z) < 0 is forward whirl (y = cos wt, z = sin wt has y + i z = exp(i w t) and
// (Y, Z) = (1, -i)). Pairs disagreeing in sign by more than 1% of the total give kMixed.
Whirl classify_whirl(const Eigen::VectorXcd& shape, const std::vector<std::pair<int, int>>& pairs);

}  // namespace whirl
