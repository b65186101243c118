// Model: workspaces, the rest state, bearing and unbalance loads.
#include "model/model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace whirl {

ModelWorkspace Model::make_workspace() const {
  ModelWorkspace ws;
  for (const BearingPlacement& p : bearings) ws.bearings.push_back(p.bearing->make_workspace());
  return ws;
}

ModelState Model::rest_state() const {
  ModelState s;
  s.q = Eigen::VectorXd::Zero(num_positions);
  s.v = Eigen::VectorXd::Zero(num_positions);
  s.ring_speed = Eigen::VectorXd::Zero(num_rings);
  s.ring_angle = Eigen::VectorXd::Zero(num_rings);
  return s;
}

BearingInput bearing_input(const BearingPlacement& p, const ModelState& s) {
  BearingInput in;
  for (std::size_t k = 0; k < p.dofs.size(); ++k) {
    in.position[k] = s.q[p.dofs[k]];
    in.velocity[k] = s.v[p.dofs[k]];
  }
  if (p.ring >= 0) {
    in.ring_speed = s.ring_speed[p.ring];
    in.ring_angle = s.ring_angle[p.ring];
  }
  in.shaft_speed = s.shaft_speed;
  in.shaft_angle = s.shaft_angle;
  return in;
}

namespace {

// The bearing loads of every bearing, or of those with (*include)[b].
void sum_bearing_loads(const Model& model, const ModelState& s, ModelWorkspace& ws,
                       Eigen::Ref<Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> torque,
                       const std::vector<bool>* include) {
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    if (include && !(*include)[b]) continue;
    const BearingPlacement& p = model.bearings[b];
    const BearingOutput out = p.bearing->evaluate(bearing_input(p, s), *ws.bearings[b]);
    for (std::size_t i = 0; i < p.dofs.size(); ++i) f(p.dofs[i]) += out.force(i);
    if (p.ring >= 0) torque(p.ring) += out.ring_torque;
  }
}

void check_include(const Model& model, const std::vector<bool>& include) {
  if (include.size() != model.bearings.size())
    throw std::invalid_argument(fmt::format(
        "add_bearing_loads: include has {} entries; expected {} (one per bearing)",
                                            include.size(), model.bearings.size()));
}

}  // namespace

void Model::add_bearing_loads(const ModelState& s, ModelWorkspace& ws,
                              Eigen::Ref<Eigen::VectorXd> f,
                              Eigen::Ref<Eigen::VectorXd> torque) const {
  sum_bearing_loads(*this, s, ws, f, torque, nullptr);
}

void Model::add_bearing_loads(const ModelState& s, ModelWorkspace& ws,
                              Eigen::Ref<Eigen::VectorXd> f, Eigen::Ref<Eigen::VectorXd> torque,
                              const std::vector<bool>& include) const {
  check_include(*this, include);
  sum_bearing_loads(*this, s, ws, f, torque, &include);
}

void Model::add_bearing_loads(const ModelState& s, ModelWorkspace& ws, Eigen::Ref<Eigen::VectorXd> f,
                              Eigen::Ref<Eigen::VectorXd> torque, const std::vector<bool>& include,
                              TaskTeam& team) const {
  check_include(*this, include);
  if (std::count(include.begin(), include.end(), true) < 2) return sum_bearing_loads(*this, s, ws, f, torque, &include);
  ws.outputs.resize(bearings.size());
  team.run(static_cast<int>(bearings.size()), [&](int b) {
    if (include[b]) ws.outputs[b] = bearings[b].bearing->evaluate(bearing_input(bearings[b], s), *ws.bearings[b]);
  });
  for (std::size_t b = 0; b < bearings.size(); ++b) {
    if (!include[b]) continue;
    const BearingPlacement& p = bearings[b];
    for (std::size_t i = 0; i < p.dofs.size(); ++i) f(p.dofs[i]) += ws.outputs[b].force(i);
    if (p.ring >= 0) torque(p.ring) += ws.outputs[b].ring_torque;
  }
}

void check_state_sizes(const Model& model, const ModelState& s, std::string_view who) {
  if (s.q.size() != model.num_positions || s.v.size() != model.num_positions ||
      s.ring_speed.size() != model.num_rings || s.ring_angle.size() != model.num_rings)
    throw std::invalid_argument(fmt::format(
        "{}: state has q {}, v {}, ring_speed {}, ring_angle {} entries; expected {} positions "
        "and {} rings", who, s.q.size(), s.v.size(), s.ring_speed.size(), s.ring_angle.size(),
        model.num_positions, model.num_rings));
}

// The unbalance mass sits at r (cos psi, sin psi) from the shaft centre, psi = phi + phase;
// its acceleration r (-psi'^2 cos - psi'' sin, -psi'^2 sin + psi'' cos) needs the force
// -m a from the rotor, so the rotor feels +m r (Omega^2 cos + Omega' sin,
// Omega^2 sin - Omega' cos) (paper Sec. 2.2: m r Omega^2 at the angle phi = int Omega dt).
void Model::add_unbalance_loads(double shaft_angle, double omega, double omega_dot,
                                Eigen::Ref<Eigen::VectorXd> f) const {
  for (const RotorUnbalance& u : rotor.unbalance) {
    const double psi = shaft_angle + u.phase;
    const double c = std::cos(psi), s = std::sin(psi);
    f(u.dof_y) += u.mass_radius * (omega * omega * c + omega_dot * s);
    f(u.dof_y + 1) += u.mass_radius * (omega * omega * s - omega_dot * c);
  }
}

}  // namespace whirl
