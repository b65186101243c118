// linearize(): structural matrices + bearing coefficients + penalty springs (linearize.h).
#include "stability/linearize.h"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rotor/sparse_triplets.h"

namespace whirl {
namespace {

// The rotor stiffness without its springs to ground (RotorSpec::springs with one end kGround,
// assembled isotropically on y and z by rotor_assembly.cc): beams and springs between nodes.
SparseMatrix strain_stiffness(const Model& model, int n) {
  Triplets t;
  append_triplets(t, model.rotor.stiffness);
  for (const SpringSpec& spring : model.spec.rotor.springs) {
    if ((spring.node_a == kGround) == (spring.node_b == kGround)) continue;
    const int node = spring.node_a == kGround ? spring.node_b : spring.node_a;
    const int d = model.rotor.nodes[node].first_dof;
    t.emplace_back(d, d, -spring.stiffness);
    t.emplace_back(d + 1, d + 1, -spring.stiffness);
  }
  SparseMatrix k(n, n);
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

// One line per film of the bearing thinner than (1 - max_eccentricity_ratio) of its clearance.
void flag_near_contact(const BearingPlacement& p, const BearingOutput& out, double max_ratio,
                       std::vector<std::string>& lines) {
  const std::vector<double> clearances = p.bearing->clearances();
  for (size_t f = 0; f < clearances.size() && f < 2; ++f) {
    const double limit = (1.0 - max_ratio) * clearances[f];
    if (out.min_thickness[f] > limit) continue;
    const char* film = clearances.size() == 1 ? "" : (f == 0 ? " inner film" : " outer film");
    lines.push_back(fmt::format("bearing '{}'{}: minimum film {:.3g} m <= (1 - {:g}) c = {:.3g} m "
                                "(eccentricity ratio {:.4f}), where `whirl bearing` stops with "
                                "eccentricity_limit",
                                p.bearing->name(), film, out.min_thickness[f], max_ratio, limit,
                                out.eccentricity_ratio[f]));
  }
}

}  // namespace

LinearSystem linearize(const Model& model, const ModelState& state, ModelWorkspace& workspace,
                       const LinearizeOptions& options) {
  const int np = model.num_positions, nr = model.num_rings, n = np + nr;
  check_state_sizes(model, state, "linearize");
  if (!(options.max_eccentricity_ratio > 0.0 && options.max_eccentricity_ratio < 1.0))
    throw std::invalid_argument(fmt::format(
        "linearize: max_eccentricity_ratio = {:g}; expected in (0, 1)", options.max_eccentricity_ratio));
  if (!(options.penalty_stiffness > 0.0))
    throw std::invalid_argument(fmt::format(
        "linearize: penalty_stiffness = {:g} N/m; expected > 0", options.penalty_stiffness));
  if (workspace.bearings.size() != model.bearings.size())
    throw std::invalid_argument("linearize: workspace was not made by this model's make_workspace()");

  const double omega = state.shaft_speed;
  Triplets m, c, k;
  append_triplets(m, model.mass);
  append_triplets(c, model.damping);
  append_triplets(c, omega * model.gyroscopic);
  append_triplets(k, model.stiffness);
  for (int r = 0; r < nr; ++r) m.emplace_back(np + r, np + r, model.ring_inertia(r));

  for (size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingPlacement& p = model.bearings[b];
    const BearingCoefficients co = p.bearing->coefficients(bearing_input(p, state), *workspace.bearings[b]);
    // Output rows: the local forces, then the ring torque (row of the ring angle DOF).
    std::vector<int> rows(p.dofs.begin(), p.dofs.end());
    if (p.ring >= 0) rows.push_back(np + p.ring);
    for (int i = 0; i < co.stiffness.rows(); ++i) {
      for (int j = 0; j < co.stiffness.cols(); ++j) {
        k.emplace_back(rows[i], p.dofs[j], co.stiffness(i, j));
        c.emplace_back(rows[i], p.dofs[j], co.damping(i, j));
      }
      // The ring angle is frozen at the operating point: a lobed ring turns continuously, so
      // its loads are periodic in time, which a constant-coefficient linearization cannot
      // represent; a -dF/dtheta column would add a static "instability" of the frozen lobe
      // position (a real positive eigenvalue) that no rotating ring has. The ring speed, which
      // the torque balance sets, is a DOF.
      if (p.ring >= 0) c.emplace_back(rows[i], np + p.ring, co.ring_speed(i));
    }
  }

  LinearSystem s;
  s.speed_hz = omega / (2.0 * std::numbers::pi);
  for (size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingPlacement& p = model.bearings[b];
    if (p.bearing->clearances().empty()) continue;
    flag_near_contact(p, p.bearing->evaluate(bearing_input(p, state), *workspace.bearings[b]),
                      options.max_eccentricity_ratio, s.near_contact);
  }
  for (int d : model.rotor.fixed_dofs) {
    k.emplace_back(d, d, options.penalty_stiffness);
    s.penalty_dofs.push_back(d);
  }
  s.mass.resize(n, n);
  s.damping.resize(n, n);
  s.stiffness.resize(n, n);
  s.mass.setFromTriplets(m.begin(), m.end());
  s.damping.setFromTriplets(c.begin(), c.end());
  s.stiffness.setFromTriplets(k.begin(), k.end());
  for (const RotorNode& node : model.rotor.nodes) s.lateral_pairs.push_back({node.first_dof, node.first_dof + 1});
  for (int r = 0; r < nr; ++r) {
    s.lateral_pairs.push_back({model.rotor.num_dofs + 2 * r, model.rotor.num_dofs + 2 * r + 1});
    s.ring_pairs.push_back(s.lateral_pairs.back());
    s.ring_angle_dofs.push_back(np + r);
  }
  s.strain_stiffness = strain_stiffness(model, n);
  std::vector<std::pair<double, std::pair<int, int>>> journals;  // by axial position
  for (size_t b = 0; b < model.bearings.size(); ++b)
    journals.push_back({model.rotor.nodes[model.spec.bearings[b].node].x,
                        {model.bearings[b].dofs[0], model.bearings[b].dofs[1]}});
  std::stable_sort(journals.begin(), journals.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& j : journals) s.journal_pairs.push_back(j.second);
  return s;
}

}  // namespace whirl
