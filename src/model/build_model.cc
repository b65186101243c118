// build_model(): the rotor plus two (y, z) DOFs per floating ring (ring mass in M, ring
// weight in the static load) and the bearings placed on their global DOFs.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/input_error.h"

#include "model/model.h"

namespace whirl {
namespace {

// The n x n matrix m embedded in the top-left corner of an n_total square.
SparseMatrix extended(const SparseMatrix& m, int n_total) {
  SparseMatrix e = m;
  e.conservativeResize(n_total, n_total);
  return e;
}

// Masses whose weight overflows (a mass of 1e308 kg under gravity) give a load of inf, and
// the equilibrium would fail far from the cause; name the node instead.
void check_finite_loads(const Model& model) {
  std::vector<std::string> problems;
  for (const RotorNode& node : model.rotor.nodes) {
    const int d = node.first_dof;
    const double m = model.mass.coeff(d, d);
    const double w_y = model.static_load(d), w_z = model.static_load(d + 1);
    if (!std::isfinite(m) || !std::isfinite(w_y) || !std::isfinite(w_z))
      problems.push_back(fmt::format(
          "{}: rotor node '{}': mass = {} kg, weight = ({}, {}) N; expected a mass whose weight "
          "under rotor.gravity is finite", model.spec.file, node.label, m, w_y, w_z));
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace

Model build_model(const CaseSpec& spec) {
  Model model;
  model.spec = spec;
  model.rotor = build_rotor(spec.rotor);
  const int n_rotor = model.rotor.num_dofs;

  for (std::size_t b = 0; b < spec.bearings.size(); ++b) {
    const BearingSpec& bs = spec.bearings[b];
    const int n_nodes = static_cast<int>(model.rotor.nodes.size());
    if (bs.node < 0 || bs.node >= n_nodes) {
      throw std::invalid_argument(
          fmt::format("bearings[{}] ('{}').node = {}; expected a node "
                      "index in [0, {})",
                      b, bs.name, bs.node, n_nodes));
    }
    BearingPlacement p;
    p.bearing = make_bearing(bs);
    const int d = model.rotor.nodes[bs.node].first_dof;
    p.dofs = {d, d + 1};
    if (p.bearing->has_ring()) {
      const int r = n_rotor + 2 * model.num_rings;
      p.dofs.insert(p.dofs.end(), {r, r + 1});
      p.ring = model.num_rings++;
    }
    model.bearings.push_back(std::move(p));
  }
  model.num_positions = n_rotor + 2 * model.num_rings;

  const int n = model.num_positions;
  model.damping = extended(model.rotor.damping, n);
  model.gyroscopic = extended(model.rotor.gyroscopic, n);
  model.stiffness = extended(model.rotor.stiffness, n);
  model.mass = extended(model.rotor.mass, n);
  model.static_load = Eigen::VectorXd::Zero(n);
  model.static_load.head(n_rotor) = model.rotor.gravity_load;
  model.ring_inertia = Eigen::VectorXd::Zero(model.num_rings);
  for (const BearingPlacement& p : model.bearings) {
    if (p.ring < 0) continue;
    const double m = p.bearing->ring_mass();
    for (int k = 0; k < 2; ++k) {
      model.mass.coeffRef(p.dofs[2 + k], p.dofs[2 + k]) += m;
      model.static_load(p.dofs[2 + k]) = m * spec.rotor.gravity(k);
    }
    model.ring_inertia(p.ring) = p.bearing->ring_polar_inertia();
  }
  model.mass.makeCompressed();
  check_finite_loads(model);
  return model;
}

}  // namespace whirl
