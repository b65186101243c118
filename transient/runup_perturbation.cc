// The seeding force of a run-up; see runup_perturbation.h.
#include "transient/runup_perturbation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace whirl {
namespace {

// The journal DOFs of every bearing, or the y, z DOFs of the listed nodes; sorted, unique.
std::vector<int> perturbed_dofs(const Model& model, const PerturbationSpec& spec) {
  std::vector<int> dofs;
  if (spec.nodes.empty()) {
    for (const BearingPlacement& b : model.bearings) dofs.insert(dofs.end(), {b.dofs[0], b.dofs[1]});
  } else {
    for (int n : spec.nodes) {
      const int y = model.rotor.nodes[static_cast<std::size_t>(n)].first_dof;
      dofs.insert(dofs.end(), {y, y + 1});
    }
  }
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  const auto& fixed = model.rotor.fixed_dofs;
  std::erase_if(dofs, [&](int d) { return std::binary_search(fixed.begin(), fixed.end(), d); });
  return dofs;
}

// Seed level per newton of static load per perturbed node, 1/sqrt(Hz).
constexpr double kLevelPerLoad = 3e-6;
constexpr double kLevelWithoutLoad = 1e-2;  // N/sqrt(Hz)

}  // namespace

double default_perturbation_level(const Model& model, const PerturbationSpec& spec) {
  Eigen::Vector2d load = Eigen::Vector2d::Zero();
  for (const RotorNode& node : model.rotor.nodes) load += model.static_load.segment<2>(node.first_dof);
  for (const BearingPlacement& b : model.bearings)
    if (b.bearing->has_ring()) load += Eigen::Vector2d(model.static_load(b.dofs[2]), model.static_load(b.dofs[3]));
  const std::size_t nodes = perturbed_dofs(model, spec).size() / 2;
  if (!(load.norm() > 0.0) || nodes == 0) return kLevelWithoutLoad;
  return kLevelPerLoad * load.norm() / static_cast<double>(nodes);
}

PerturbationSpec with_level(const Model& model, PerturbationSpec spec) {
  if (!spec.level_given) {
    spec.level = default_perturbation_level(model, spec);
    spec.level_given = true;
  }
  return spec;
}

RunupPerturbation::RunupPerturbation(const Model& model, const PerturbationSpec& stated) {
  if (!stated.enabled) return;
  const PerturbationSpec spec = with_level(model, stated);
  dofs_ = perturbed_dofs(model, spec);
  const double df = spec.line_spacing_hz;
  lines_ = static_cast<int>(std::floor((spec.band_high_hz - spec.band_low_hz) / df + 1e-9));
  if (lines_ < 1) {
    dofs_.clear();
    return;
  }
  first_line_rad_ = 2.0 * std::numbers::pi * (spec.band_low_hz + 0.5 * df);
  spacing_rad_ = 2.0 * std::numbers::pi * df;
  const double amplitude = spec.level * std::sqrt(2.0 * df);
  // Phases from the raw 64-bit draws (the standard fixes mt19937_64's sequence, not that
  // of its distributions): the top 53 bits as a fraction of a turn.
  std::mt19937_64 generator(spec.seed);
  coefficients_.reserve(dofs_.size() * static_cast<std::size_t>(lines_));
  for (std::size_t d = 0; d < dofs_.size() * static_cast<std::size_t>(lines_); ++d) {
    const double turn = static_cast<double>(generator() >> 11) * 0x1.0p-53;
    coefficients_.push_back(std::polar(amplitude, 2.0 * std::numbers::pi * turn));
  }
}

void RunupPerturbation::add(double t, Eigen::Ref<Eigen::VectorXd> f) const {
  if (dofs_.empty()) return;
  const std::complex<double> w = std::polar(1.0, spacing_rad_ * t);
  const std::complex<double> carrier = std::polar(1.0, first_line_rad_ * t);
  for (std::size_t d = 0; d < dofs_.size(); ++d) {
    const std::complex<double>* c = coefficients_.data() + d * static_cast<std::size_t>(lines_);
    std::complex<double> sum = c[lines_ - 1];
    for (int k = lines_ - 2; k >= 0; --k) sum = sum * w + c[k];
    f(dofs_[d]) += (carrier * sum).real();
  }
}

}  // namespace whirl
