// Validation of the run-up integrator (transient/runup.h) with nonlinear films: a small
// perturbation of the static equilibrium of the Laval rotor (paper App. A.1, short-bearing
// films) along the least-damped mode decays or grows at the rate Re(lambda) of that mode
// of the linearized system (paper eq. 2). The reference is independent of the integrator:
// the equilibrium by Newton on K q = F_b(q, 0) + F_g, the bearing coefficients by central
// differences of Model::add_bearing_loads, and the generalized eigenproblem
//   [0 I; -K_t -C_t] z = lambda [I 0; 0 M] z
// solved with Eigen's real QZ (M is singular: massless journals).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <numbers>

#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

// Constant speed (set per test), tight tolerances for a rate fit over small amplitudes.
constexpr const char* kRunup = R"(profile = "constant"
speed_start = 100
duration = 0.2
sample_rate = 20000
rtol = 1e-9
atol = 1e-14
)";

constexpr double kClearance = 9e-3 * 3.58e-3;

Eigen::VectorXd bearing_forces(const Model& m, ModelWorkspace& ws, const ModelState& s) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_positions), t = Eigen::VectorXd::Zero(m.num_rings);
  m.add_bearing_loads(s, ws, f, t);
  return f;
}

struct Linearization {
  ModelState equilibrium;
  Eigen::MatrixXd stiffness, damping;  // K + K_b, D + Omega G + C_b
};

Linearization linearize(const Model& m, double speed_hz) {
  ModelWorkspace ws = m.make_workspace();
  ModelState s = m.rest_state();
  s.shaft_speed = 2.0 * std::numbers::pi * speed_hz;
  for (const auto& b : m.bearings) s.q(b.dofs[1]) = -0.3 * kClearance;  // start below centre
  const int n = m.num_positions;
  const Eigen::MatrixXd k = Eigen::MatrixXd(m.stiffness);
  const double h = 1e-5 * kClearance;
  const auto jac = [&](bool velocity) {
    Eigen::MatrixXd j(n, n);
    for (int c = 0; c < n; ++c) {
      ModelState p = s, q = s;
      (velocity ? p.v : p.q)(c) += h * (velocity ? s.shaft_speed : 1.0);
      (velocity ? q.v : q.q)(c) -= h * (velocity ? s.shaft_speed : 1.0);
      j.col(c) = -(bearing_forces(m, ws, p) - bearing_forces(m, ws, q)) / (2.0 * h * (velocity ? s.shaft_speed : 1.0));
    }
    return j;
  };
  // Newton on r(q) = K q - F_b(q, 0) - F_g, with a step limited to 0.1 c near the walls.
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd r = k * s.q - bearing_forces(m, ws, s) - m.static_load;
    if (r.norm() < 1e-10 * m.static_load.norm()) break;
    Eigen::VectorXd dq = (k + jac(false)).partialPivLu().solve(-r);
    const double step = dq.lpNorm<Eigen::Infinity>();
    if (step > 0.1 * kClearance) dq *= 0.1 * kClearance / step;
    s.q += dq;
  }
  Linearization lin;
  lin.equilibrium = s;
  lin.stiffness = k + jac(false);
  lin.damping = Eigen::MatrixXd(m.damping) + s.shaft_speed * Eigen::MatrixXd(m.gyroscopic) + jac(true);
  return lin;
}

struct Mode {
  std::complex<double> lambda;
  Eigen::VectorXcd shape;  // [q; v]
};

Mode least_damped_mode(const Model& m, const Linearization& lin) {
  const int n = m.num_positions;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n), b = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -lin.stiffness;
  a.bottomRightCorner(n, n) = -lin.damping;
  b.topLeftCorner(n, n).setIdentity();
  b.bottomRightCorner(n, n) = Eigen::MatrixXd(m.mass);
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(a, b, true);
  Mode best{{-1e300, 0.0}, {}};
  for (int i = 0; i < 2 * n; ++i) {
    if (std::abs(ges.betas()(i)) < 1e-12 * std::abs(ges.alphas()(i))) continue;  // infinite
    const std::complex<double> l = ges.alphas()(i) / ges.betas()(i);
    if (l.imag() > 0.0 && l.real() > best.lambda.real()) best = {l, ges.eigenvectors().col(i)};
  }
  return best;
}

// Growth rate of the least-damped mode measured in a run from the equilibrium perturbed
// along that mode: slope of log |extrema| of the disk's y deviation (for a damped sine
// e^{st} cos(wt + p) the extrema are evenly spaced and their magnitudes are exactly
// exponential in t).
double measured_rate(const Model& m, const Linearization& lin, const Mode& mode, double duration) {
  const int n = m.num_positions;
  // Real initial state Re(z) scaled so that the journals move by 1e-3 c: amplitude effects
  // on the rate are of order (1e-3 c / c) relative.
  Eigen::VectorXcd z = mode.shape;
  double journal = 0.0;
  for (const auto& b : m.bearings) journal = std::max({journal, std::abs(z(b.dofs[0])), std::abs(z(b.dofs[1]))});
  z *= 1e-3 * kClearance / journal;
  RunupOptions o = test::quiet();
  ModelState s0 = lin.equilibrium;
  s0.q += z.head(n).real();
  s0.v = z.tail(n).real();
  o.initial_state = s0;
  RunupSpec spec = m.spec.runup;
  spec.duration = duration;
  spec.record = {"disk.y"};
  o.runup = spec;
  const RunupResult r = run_runup(m, o);
  EXPECT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const int disk_y = m.rotor.nodes[1].first_dof;
  const auto y = r.recording.column("disk.y");
  const double dt = 1.0 / spec.sample_rate;
  // Extrema after the first 3 periods (other modes, excited by the film's nonlinearity and
  // the consistent start of the algebraic journal velocities, are more strongly damped).
  const double period = 2.0 * std::numbers::pi / mode.lambda.imag();
  std::vector<double> t_ext, log_ext;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double a = y[i - 1] - lin.equilibrium.q(disk_y), b = y[i] - lin.equilibrium.q(disk_y),
                 c = y[i + 1] - lin.equilibrium.q(disk_y);
    if (i * dt < 3.0 * period || std::abs(b) < std::abs(a) || std::abs(b) <= std::abs(c)) continue;
    const double den = a - 2.0 * b + c;  // parabola through three samples
    const double d = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
    t_ext.push_back((i + d) * dt);
    log_ext.push_back(std::log(std::abs(b - 0.25 * (a - c) * d)));
  }
  EXPECT_GE(t_ext.size(), 10u);
  Eigen::MatrixXd x(t_ext.size(), 2);
  Eigen::VectorXd l(t_ext.size());
  for (std::size_t i = 0; i < t_ext.size(); ++i) {
    x.row(i) << 1.0, t_ext[i];
    l(i) = log_ext[i];
  }
  return x.colPivHouseholderQr().solve(l)(1);
}

void expect_rate(double speed_hz, bool unstable) {
  // Without unbalance: the free motion about the equilibrium.
  const Model m = build_model(test::laval_case(
      {.name = "laval-short", .unbalance = false, .runup = kRunup},
      {fmt::format("runup.speed_start={}", speed_hz)}));
  const Linearization lin = linearize(m, speed_hz);
  const Mode mode = least_damped_mode(m, lin);
  ASSERT_EQ(mode.lambda.real() > 0.0, unstable) << "lambda = " << mode.lambda;
  // Three periods to settle, then a change of the amplitude by e^4 (x 55) or 8 periods:
  // long enough for a fit over many extrema, short enough that a growing mode stays below
  // 0.06 c and a decaying one well above the integration error.
  const double period = 2.0 * std::numbers::pi / mode.lambda.imag();
  const double rate = measured_rate(m, lin, mode,
                                    3.0 * period + std::max(4.0 / std::abs(mode.lambda.real()), 8.0 * period));
  EXPECT_EQ(rate > 0.0, unstable) << rate;
  // 5 %: the perturbation's own nonlinearity (amplitudes up to 0.06 c for the growing
  // mode) and the finite-difference linearization (1e-5 c steps) change the rate by far
  // less; seen: -50.248 vs -50.252 /s at 180 Hz, 66.39 vs 65.99 /s at 260 Hz.
  EXPECT_NEAR(rate, mode.lambda.real(), 0.05 * std::abs(mode.lambda.real()))
      << "speed " << speed_hz << " Hz, lambda = " << mode.lambda;
}

// The short-bearing Laval rotor loses stability between 200 and 300 Hz (Re(lambda) of its
// whirl mode: -18 /s at 200 Hz, +112 /s at 300 Hz, from the linearization above).
TEST(PerturbationDecay, StableBelowTheWhirlOnset) { expect_rate(180.0, false); }

TEST(PerturbationDecay, UnstableAboveTheWhirlOnset) { expect_rate(260.0, true); }

}  // namespace
}  // namespace whirl
