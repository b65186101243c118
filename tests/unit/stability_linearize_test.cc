// Unit tests of linearize() (stability/linearize.h): the assembled matrices of a lumped
// Jeffcott rotor in a speed-dependent linear bearing, its onset speed end to end
// (Model -> linearize -> run_campbell) against the closed form c w_n / q, and insensitivity
// of a supported shaft's eigenvalues to the penalty stiffness (docs/design.md §4.4).
#include "stability/linearize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stability/campbell.h"
#include "support/journal_case.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMass = 2.0, kStiffness = 1e6, kDamping = 200.0, kCross = 250.0;

// The disk is the one lumped node, its shaft the bearing.
CaseSpec jeffcott_case() {
  BearingSpec b;
  b.name = "film";
  b.kind = BearingKind::kLinear;
  b.linear.stiffness = kStiffness * Eigen::Matrix2d::Identity();
  b.linear.damping = kDamping * Eigen::Matrix2d::Identity();
  b.linear.speed_stiffness << 0.0, kCross, -kCross, 0.0;  // K = K0 + Omega K_s
  return test::journal_in_bearing(kMass, b);
}

TEST(Linearize, LumpedJeffcottMatricesAndOnset) {
  const Model model = build_model(jeffcott_case());
  ModelWorkspace ws = model.make_workspace();
  ModelState state = model.rest_state();
  state.shaft_speed = kTwoPi * 50.0;
  const LinearSystem s = linearize(model, state, ws);
  EXPECT_DOUBLE_EQ(s.speed_hz, 50.0);
  Eigen::Matrix2d k;
  k << kStiffness, kCross * state.shaft_speed, -kCross * state.shaft_speed, kStiffness;
  EXPECT_TRUE(Eigen::MatrixXd(s.stiffness).isApprox(k, 1e-15));
  EXPECT_TRUE(Eigen::MatrixXd(s.damping).isApprox(kDamping * Eigen::Matrix2d::Identity(), 1e-15));
  EXPECT_TRUE(Eigen::MatrixXd(s.mass).isApprox(kMass * Eigen::Matrix2d::Identity(), 1e-15));
  EXPECT_TRUE(s.penalty_dofs.empty());
  ASSERT_EQ(s.lateral_pairs.size(), 1u);

  // Closed form (tests/validation/stability_jeffcott_cross_coupling_test.cc):
  // Omega_onset = c w_n / q; bisection to 1e-8 gives 1e-6 with margin.
  CampbellOptions o;
  for (int i = 0; i < 6; ++i) o.speeds_hz.push_back(20.0 + 50.0 * i);
  o.modal.modes = 2;
  const CampbellResult r = run_campbell(
      [&](double speed_hz) {
        ModelWorkspace w = model.make_workspace();
        ModelState st = model.rest_state();
        st.shaft_speed = kTwoPi * speed_hz;
        return linearize(model, st, w);
      },
      o);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.onset);
  const double onset_hz = kDamping * std::sqrt(kStiffness / kMass) / kCross / kTwoPi;
  EXPECT_NEAR(r.onset->speed_hz, onset_hz, 1e-6 * onset_hz);
}

TEST(Linearize, SupportedShaftInsensitiveToPenaltyStiffness) {
  // Steel shaft 0.5 m x 20 mm, 10 elements, pinned at both ends by supports (penalty springs).
  CaseSpec spec;
  ShaftRunSpec run;
  run.to = 0.5;
  run.elements = 10;
  run.outer_diameter = 0.02;
  run.material = {"steel", 210e9, 0.3, 7850.0};
  spec.rotor.shaft.push_back(run);
  for (int i = 0; i <= run.elements; ++i) {
    NodeSpec node;
    node.x = run.to * i / run.elements;
    node.on_shaft = true;
    spec.rotor.nodes.push_back(node);
  }
  spec.rotor.supports = {{0, true, true}, {run.elements, true, true}};
  const Model model = build_model(spec);
  ModelWorkspace ws = model.make_workspace();
  ModelState state = model.rest_state();
  state.shaft_speed = kTwoPi * 100.0;
  ModalOptions mo;
  mo.modes = 6;
  LinearizeOptions lo;
  lo.penalty_stiffness = 1e12;
  const LinearSystem soft = linearize(model, state, ws, lo);
  EXPECT_EQ(soft.penalty_dofs.size(), 4u);
  lo.penalty_stiffness = 1e14;
  const LinearSystem stiff = linearize(model, state, ws, lo);
  const ModalResult a = solve_modes(soft, mo), b = solve_modes(stiff, mo);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
  ASSERT_EQ(a.modes.size(), 6u);
  ASSERT_EQ(b.modes.size(), 6u);
  EXPECT_TRUE(a.penalty_modes.empty());
  // The support flexibility shifts the eigenvalues by ~ (48 EI / L^3) / k_p ~ 6e-7 at 1e12
  // N/m: 1e-4 (docs/design.md §4.4) is met with two orders of magnitude to spare.
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(std::abs(a.modes[j].eigenvalue - b.modes[j].eigenvalue), 1e-4 * std::abs(b.modes[j].eigenvalue))
        << "mode " << j;
  EXPECT_THROW(linearize(model, state, ws, LinearizeOptions{0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
