// Model: workspaces, the rest state, bearing and unbalance loads.
#include "model/model.h"

#include <cmath>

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

void Model::add_bearing_loads(const ModelState& s, ModelWorkspace& ws,
                              Eigen::Ref<Eigen::VectorXd> f,
                              Eigen::Ref<Eigen::VectorXd> torque, const std::vector<bool>& only) const {
  for (std::size_t b = 0; b < bearings.size(); ++b) {
    if (!only.empty() && !only[b]) continue;
    const BearingPlacement& p = bearings[b];
    const BearingOutput out = p.bearing->evaluate(bearing_input(p, s), *ws.bearings[b]);
    for (std::size_t i = 0; i < p.dofs.size(); ++i) f(p.dofs[i]) += out.force(i);
    if (p.ring >= 0) torque(p.ring) += out.ring_torque;
  }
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
