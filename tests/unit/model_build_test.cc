// Unit tests of build_model() and Model: DOF layout with floating rings (ring y, z after
// the rotor DOFs), ring mass and weight, bearing placement, bearing loads scattered to
// their global DOFs, and the unbalance force with its angular-acceleration term, whose
// sign is checked against a finite-difference acceleration of the unbalance mass.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "model/model.h"
#include "rotor/shaft_run.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

FilmSpec film(double radius, double clearance) { return test::plain_film(radius, 5e-3, clearance, 6.4e-3); }

// A 3-element shaft (nodes 0..3), a lumped node, a linear bearing at node 1 and floating
// ring bearings at nodes 2 and 3.
CaseSpec ring_case() {
  CaseSpec c;
  ShaftRunSpec run;
  run.to = 0.03;
  run.elements = 3;
  run.outer_diameter = 7.5e-3;
  run.material = {"steel", 210e9, 0.3, 7850};
  c.rotor.shaft.push_back(run);
  for (double x : shaft_run_stations(run)) c.rotor.nodes.push_back({"", x, 0.0, true});
  c.rotor.nodes.push_back({"extra", 0.04, 0.2, false});
  c.rotor.springs.push_back({3, 4, 1e5, 0.0});
  c.rotor.unbalance.push_back({0, 1e-3, 75e-6, 0.3});
  c.rotor.unbalance.push_back({3, 1e-3, -50e-6, 0.0});
  BearingSpec lin;
  lin.name = "support";
  lin.node = 1;
  lin.kind = BearingKind::kLinear;
  lin.linear.stiffness = Eigen::Matrix2d::Identity() * 1e7;
  c.bearings.push_back(lin);
  for (int node : {2, 3}) {
    BearingSpec fr;
    fr.name = node == 2 ? "turbine" : "compressor";
    fr.node = node;
    fr.kind = BearingKind::kFloatingRing;
    fr.inner = film(3.75e-3, 12.5e-6);
    fr.outer = film(6.5e-3, 35e-6);
    fr.ring_mass = node == 2 ? 3e-3 : 4e-3;
    fr.ring_polar_inertia = node == 2 ? 1e-9 : 2e-9;
    c.bearings.push_back(fr);
  }
  return c;
}

TEST(Model, DofLayoutWithRings) {
  const Model m = build_model(ring_case());
  EXPECT_EQ(m.rotor.num_dofs, 18);
  EXPECT_EQ(m.num_rings, 2);
  EXPECT_EQ(m.num_positions, 22);
  ASSERT_EQ(m.bearings.size(), 3u);
  EXPECT_EQ(m.bearings[0].dofs, (std::vector<int>{4, 5}));
  EXPECT_EQ(m.bearings[0].ring, -1);
  EXPECT_EQ(m.bearings[1].dofs, (std::vector<int>{8, 9, 18, 19}));
  EXPECT_EQ(m.bearings[1].ring, 0);
  EXPECT_EQ(m.bearings[2].dofs, (std::vector<int>{12, 13, 20, 21}));
  EXPECT_EQ(m.bearings[2].ring, 1);
  EXPECT_EQ(m.bearings[2].bearing->name(), "compressor");
  EXPECT_EQ(m.ring_inertia, Eigen::Vector2d(1e-9, 2e-9));
  for (const SparseMatrix* s : {&m.mass, &m.damping, &m.gyroscopic, &m.stiffness}) {
    EXPECT_EQ(s->rows(), 22);
    EXPECT_EQ(s->cols(), 22);
  }
  const Eigen::MatrixXd mass(m.mass);
  EXPECT_EQ(mass(18, 18), 3e-3);
  EXPECT_EQ(mass(21, 21), 4e-3);
  EXPECT_EQ(mass.bottomRows(4).leftCols(18).norm(), 0.0);
  EXPECT_EQ(Eigen::MatrixXd(m.stiffness).bottomRows(4).norm(), 0.0);
  EXPECT_TRUE(mass.topLeftCorner(18, 18).isApprox(Eigen::MatrixXd(m.rotor.mass)));
  // Rotor gravity, then the ring weights m g (default gravity (0, -9.81)).
  EXPECT_EQ(m.static_load.head(18), m.rotor.gravity_load);
  EXPECT_EQ(m.static_load.tail(4), Eigen::Vector4d(0, -9.81 * 3e-3, 0, -9.81 * 4e-3));
  const ModelState s = m.rest_state();
  EXPECT_EQ(s.q.size(), 22);
  EXPECT_EQ(s.v.size(), 22);
  EXPECT_EQ(s.ring_speed.size(), 2);
  EXPECT_EQ(s.ring_angle.size(), 2);
}

TEST(Model, BearingLoadsGoToTheirDofs) {
  const Model m = build_model(ring_case());
  ModelState s = m.rest_state();
  for (int i = 0; i < m.num_positions; ++i) {
    s.q(i) = 1e-6 * std::sin(1.0 + i);
    s.v(i) = 1e-3 * std::cos(2.0 + i);
  }
  s.ring_speed << 1500, 1800;
  s.ring_angle << 0.2, 0.5;
  s.shaft_speed = 6000;
  s.shaft_angle = 1.0;
  ModelWorkspace ws = m.make_workspace();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_positions);
  Eigen::VectorXd torque = Eigen::VectorXd::Zero(2);
  m.add_bearing_loads(s, ws, f, torque);

  Eigen::VectorXd expected = Eigen::VectorXd::Zero(m.num_positions);
  Eigen::Vector2d expected_torque = Eigen::Vector2d::Zero();
  for (const BearingPlacement& p : m.bearings) {
    const BearingInput in = bearing_input(p, s);
    // The gather itself: every local position and velocity is the state's entry at its DOF.
    for (std::size_t i = 0; i < p.dofs.size(); ++i) {
      EXPECT_EQ(in.position(i), s.q(p.dofs[i]));
      EXPECT_EQ(in.velocity(i), s.v(p.dofs[i]));
    }
    if (p.ring >= 0) {
      EXPECT_EQ(in.ring_speed, s.ring_speed(p.ring));
    }
    auto bws = p.bearing->make_workspace();
    const BearingOutput out = p.bearing->evaluate(in, *bws);
    for (std::size_t i = 0; i < p.dofs.size(); ++i) expected(p.dofs[i]) += out.force(i);
    if (p.ring >= 0) expected_torque(p.ring) += out.ring_torque;
  }
  EXPECT_TRUE(f.isApprox(expected, 1e-14));
  EXPECT_TRUE(torque.isApprox(expected_torque, 1e-14));
  EXPECT_NE(f(19), 0.0);
  EXPECT_EQ(f(0), 0.0);  // no bearing at node 0
  EXPECT_NE(torque(1), 0.0);
}

TEST(Model, UnbalanceForceIsMinusMassTimesAccelerationOfTheUnbalanceMass) {
  const Model m = build_model(ring_case());
  // psi(t) = phi0 + w0 t + a t^2 / 2; the mass at r (cos psi, sin psi) needs the force
  // m r'' from the shaft, which feels -m r''. Central second difference of r(t).
  const double phi0 = 0.8, w0 = 3000.0, acc = 2.0e4;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_positions);
  m.add_unbalance_loads(phi0, w0, acc, f);
  const double h = 1e-6;
  for (const UnbalanceSpec& u : ring_case().rotor.unbalance) {
    const auto pos = [&](double t) -> Eigen::Vector2d {
      const double psi = phi0 + w0 * t + 0.5 * acc * t * t + u.phase;
      return Eigen::Vector2d(std::cos(psi), std::sin(psi)) * u.radius;
    };
    const Eigen::Vector2d accel = (pos(h) - 2 * pos(0) + pos(-h)) / (h * h);
    const int dof = m.rotor.nodes[u.node].first_dof;
    // Second difference: truncation (w0 h)^2 / 12 ~ 1e-6, roundoff eps / (w0 h)^2 ~ 1e-11.
    EXPECT_TRUE(f.segment<2>(dof).isApprox(-u.mass * accel, 1e-5)) << "node " << u.node;
  }
  EXPECT_EQ(f.segment<2>(4), Eigen::Vector2d::Zero());
}

TEST(Model, RejectsABearingOnAMissingNode) {
  CaseSpec c = ring_case();
  c.bearings[1].node = 7;
  try {
    build_model(c);
    FAIL() << "a bad bearing node must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bearings[1] ('turbine').node = 7"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace whirl
