// RunupPerturbation: the seeding force of [runup.perturbation] (PerturbationSpec,
// io/case_spec.h): per perturbed DOF a sum of cosines at f_k = band_low + (k + 1/2) df with
// amplitude sqrt(2 S^2 df) (one-sided spectral level S in N/sqrt(Hz)) and phases from a
// 64-bit Mersenne twister with the case's seed, so the same case gives the same force on
// every machine. A sum of sines is smooth in t: IDA's error control sees no jumps, as it
// would with a sampled random force. Evaluated by Horner's scheme in exp(i 2 pi df t).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "model/model.h"

namespace whirl {

// The level a perturbation without a stated one gets: 3e-6 /sqrt(Hz) times the static load
// (the weight of rotor and rings, N) per perturbed node, so that the seeded whirl starts at
// a similar fraction of the clearance on rotors of any size; 1e-2 N/sqrt(Hz) without loads.
double default_perturbation_level(const Model& model, const PerturbationSpec& spec);

// spec with its level: the stated one, else default_perturbation_level (level_given set).
PerturbationSpec with_level(const Model& model, PerturbationSpec spec);

class RunupPerturbation {
 public:
  RunupPerturbation() = default;  // no force
  // spec.enabled false: no force. Nodes: spec.nodes, else the journal node of every
  // bearing; the force acts on their y and z DOFs, independently phased. The level is
  // with_level(model, spec)'s.
  RunupPerturbation(const Model& model, const PerturbationSpec& spec);

  bool empty() const { return dofs_.empty(); }
  int lines() const { return lines_; }
  const std::vector<int>& dofs() const { return dofs_; }  // model DOFs it acts on
  // Adds the force at time t (s) to f (size num_positions).
  void add(double t, Eigen::Ref<Eigen::VectorXd> f) const;

 private:
  double first_line_rad_ = 0.0, spacing_rad_ = 0.0;  // 2 pi f_0, 2 pi df
  int lines_ = 0;
  std::vector<int> dofs_;
  std::vector<std::complex<double>> coefficients_;  // per DOF, lines_ amplitudes A e^{i phi}
};

}  // namespace whirl
