// RingSpeedBalance (transient/ring_speed_balance.h): the nested torque balance of a floating
// ring without polar inertia, against Petroff's closed form on a centred ring and against
// its own torque residual on an eccentric, moving state; and the run-up Newton matrix's
// rows of a nested ring (runup_jacobian.h) against differences of the residual.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "io/case_reader.h"
#include "support/floating_ring_case.h"
#include "transient/ring_speed_balance.h"
#include "transient/runup_problem.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSpeedHz = 1000.0;  // the case's constant speed
constexpr double kRtol = 1e-8;       // the case's [runup] rtol

// Short films of the turbocharger's rings (tests/support/floating_ring_case.h), a 50 g journal.
Model ring_model() { return build_model(read_case_string(test::kFloatingRingCase, "ring.toml")); }

// Journal and ring off centre and moving: both films eccentric and squeezed (~0.3-0.5 of
// their clearances, 12.5 and 35 um).
void displace(const Model& model, ModelState& s) {
  const std::vector<int>& dofs = model.bearings[0].dofs;
  const double q[4] = {9e-6, -4e-6, 6e-6, 5e-6}, v[4] = {0.02, -0.01, -0.005, 0.01};
  for (int i = 0; i < 4; ++i) {
    s.q(dofs[i]) = q[i];
    s.v(dofs[i]) = v[i];
  }
}

struct Balance {
  Model model = ring_model();
  SpeedProfile profile = SpeedProfile::constant(kSpeedHz);
  ReducedDae dae{model, profile, 0.0};
  RunupTolerances tolerances{dae, 1e-9, kRtol, kTwoPi * kSpeedHz};
  RingSpeedBalance balance{dae, tolerances};
  // IDA's weight of the ring speed w: the balance's accuracy is kDefaultAccuracy of it.
  double weight(double w) const { return kRtol * kTwoPi * kSpeedHz + kRtol * std::abs(w); }
};

// Concentric films carry Petroff's torques T = 2 pi eta R^3 L dOmega / c (Hamrock, Schmid &
// Jacobson, Fundamentals of Machine Elements, Petroff's equation): the ring runs at
// Omega a / (a + b), a = R_i^3 L_i / c_i, b = R_o^3 L_o / c_o (the same viscosity), here
// from a ring at rest. The torque is linear in w: the secant is exact after one step.
TEST(RingSpeedBalance, CentredRingRunsAtThePetroffRatio) {
  Balance b;
  ASSERT_EQ(b.balance.size(), 1u);
  ModelState& s = b.dae.state();
  b.dae.state_at(0.0, std::vector<double>(b.dae.size(), 0.0).data());
  EXPECT_EQ(s.ring_speed(0), 0.0);
  b.balance.solve(0.0);
  const double a = std::pow(3.75e-3, 3) * 5e-3 / 12.5e-6, c = std::pow(6.5e-3, 3) * 8e-3 / 35e-6;
  const double expected = kTwoPi * kSpeedHz * a / (a + c);
  EXPECT_NEAR(b.balance.speed(0), expected, RingSpeedBalance::kDefaultAccuracy * b.weight(expected));
  EXPECT_EQ(s.ring_speed(0), b.balance.speed(0));  // left in the state
  EXPECT_LE(b.balance.statistics().evaluations, 4);
}

// On an eccentric, squeezed state the torque is nonlinear in w; at w* it is within the
// accuracy's share of IDA's tolerance times |dT/dw| (central difference, fresh workspace).
TEST(RingSpeedBalance, TorqueAtTheNestedSpeedIsWithinItsTolerance) {
  Balance b;
  b.dae.state_at(0.0, std::vector<double>(b.dae.size(), 0.0).data());
  displace(b.model, b.dae.state());
  b.balance.solve(0.0);
  const BearingPlacement& p = b.model.bearings[0];
  const auto ws = p.bearing->make_workspace();
  BearingInput in = bearing_input(p, b.dae.state());
  const double w = in.ring_speed, dw = 1e-3 * w;
  const double torque = p.bearing->evaluate(in, *ws).ring_torque;
  in.ring_speed = w + dw;
  const double plus = p.bearing->evaluate(in, *ws).ring_torque;
  in.ring_speed = w - dw;
  const double slope = (plus - p.bearing->evaluate(in, *ws).ring_torque) / (2.0 * dw);
  ASSERT_LT(slope, 0.0);
  EXPECT_GT(w, 0.1 * kTwoPi * kSpeedHz);
  EXPECT_LT(std::abs(torque), RingSpeedBalance::kDefaultAccuracy * b.weight(w) * std::abs(slope));
  // The same state from IDA's ring speed off by 1 % solves again, with the carried slope.
  const long before = b.balance.statistics().evaluations;
  b.dae.state().ring_speed(0) = 1.01 * w;
  b.balance.solve(0.0);
  EXPECT_NEAR(b.balance.speed(0), w, 2.0 * RingSpeedBalance::kDefaultAccuracy * b.weight(w));
  EXPECT_LE(b.balance.statistics().evaluations - before, 4);
}

// values is on pattern in CSC order; 0 off the pattern.
double entry(const SparseMatrix& pattern, const std::vector<double>& values, int row, int col) {
  for (int p = pattern.outerIndexPtr()[col]; p < pattern.outerIndexPtr()[col + 1]; ++p)
    if (pattern.innerIndexPtr()[p] == row) return values[p];
  return 0.0;
}

// The Newton matrix's nested rows are the residual's derivatives: the ring-speed row
// d(w - w*)/dy, the angle row d(theta' - w*)/dy and the loads' rows at w*(y), the w column
// in the first only; against central differences of the residual over each position and
// velocity, to ten times the relative truncation of the matrix's forward differences (the
// step 1e-4 c_i over the inner film's gap c_i (1 - eps)) of the row's largest entry.
TEST(RingSpeedBalance, NestedRowsOfTheNewtonMatrixAreTheResidualsDerivatives) {
  const Model model = ring_model();
  const SpeedProfile profile = SpeedProfile::constant(kSpeedHz);
  RunupProblem problem(model, profile, 0.0, 1e-9, kRtol, kTwoPi * kSpeedHz);
  const ReducedDae& dae = problem.dae();
  ModelState s = model.rest_state();
  displace(model, s);
  s.ring_speed(0) = 0.3 * kTwoPi * kSpeedHz;
  const int n = problem.size();
  std::vector<double> y(n), yp(n), res(n), plus(n), minus(n);
  problem.pack(s, y.data(), yp.data());
  problem.residual(0.0, y.data(), yp.data(), res.data());
  y[dae.ring_speed_index(0)] -= res[dae.ring_speed_index(0)];  // at w*, as IDA's iterates near it
  problem.jacobian(0.0, 0.0, y.data());
  const std::vector<double> values = problem.jacobian_values();
  std::vector<int> rows = {dae.ring_speed_index(0), dae.ring_angle_index(0)};
  for (int k = 0; k < dae.num_free(); ++k) rows.push_back(dae.velocity_index(k));
  for (int row : rows) {
    std::vector<double> derivative(n, 0.0);
    double scale = 0.0;
    for (int col = 0; col < 2 * dae.num_free(); ++col) {
      const double h = 1e-4 * (col < dae.num_free() ? 12.5e-6 : 12.5e-6 * kTwoPi * kSpeedHz);
      std::vector<double> yh = y;
      yh[col] = y[col] + h;
      problem.residual(0.0, yh.data(), yp.data(), plus.data());
      yh[col] = y[col] - h;
      problem.residual(0.0, yh.data(), yp.data(), minus.data());
      derivative[col] = (plus[row] - minus[row]) / (2.0 * h);
      scale = std::max(scale, std::abs(derivative[col]));
    }
    ASSERT_GT(scale, 0.0) << "row " << row;
    const double eps = std::hypot(9e-6 - 6e-6, -4e-6 - 5e-6) / 12.5e-6;  // displace()
    const double truncation = 1e-4 / (1.0 - eps);
    for (int col = 0; col < 2 * dae.num_free(); ++col)
      EXPECT_NEAR(entry(problem.jacobian_pattern(), values, row, col), derivative[col], 10.0 * truncation * scale)
          << "row " << row << ", column " << col;
    const double w_entry = entry(problem.jacobian_pattern(), values, row, dae.ring_speed_index(0));
    EXPECT_EQ(w_entry, row == dae.ring_speed_index(0) ? 1.0 : 0.0) << "row " << row;
  }
}

}  // namespace
}  // namespace whirl
