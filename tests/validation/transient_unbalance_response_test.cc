// Validation of the run-up integrator (transient/runup.h) against the harmonic response of
// a linear rotor: at constant speed Omega the steady unbalance response of
//   M q'' + (D + Omega G + C_b) q' + (K + K_b) q = F_g + Re(F e^{i Omega t})
// is q = q_s + Re(X e^{i Omega t}) with (K + K_b) q_s = F_g and
//   (K + K_b - Omega^2 M + i Omega (D + Omega G + C_b)) X = F,
// F = U Omega^2 (1, -i) e^{i phase} at the unbalance node (forced response of a rotor:
// Friswell et al., Dynamics of Rotating Machines, 2010, Sec. 6.4, eq. 6.27 ff.). The
// reference is solved here with Eigen's complex LU; the integrator runs the nonlinear
// machinery (IDA, bearing Jacobians by finite differences) on the same equations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <numbers>

#include "io/case_reader.h"
#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Timoshenko steel shaft with a gyroscopic disk off-centre, in anisotropic, cross-coupled
// linear bearings with a little shaft (Rayleigh) damping.
constexpr const char* kFlexibleRotor = R"(
[case]
name = "flexible-linear"
[materials.steel]
youngs_modulus = 210e9
poisson_ratio = 0.3
density = 7850
[rotor]
gravity = [0.0, -9.81]
[[rotor.shaft]]
from = 0.0
to = 0.5
elements = 4
outer_diameter = 0.02
material = "steel"
rayleigh = [0.0, 2e-5]
[[rotor.disks]]
at = 0.25
mass = 3.0
polar_inertia = 0.012
diametral_inertia = 0.0065
[[rotor.unbalance]]
at = 0.25
mass = 2e-4
radius = 0.05
phase_deg = 30.0
[[bearings]]
name = "left"
at = 0.0
type = "linear"
stiffness = [[4e5, 5e4], [-3e4, 6e5]]
damping = [[1500.0, 100.0], [100.0, 2000.0]]
[[bearings]]
name = "right"
at = 0.5
type = "linear"
stiffness = [[5e5, -4e4], [2e4, 7e5]]
damping = [[1800.0, 0.0], [0.0, 1600.0]]
[runup]
profile = "constant"
speed_start = 70
duration = 1.0
sample_rate = 8000
rtol = 1e-8
atol = 1e-12
)";

// Laval rotor (paper App. A.1) with massless journals in linear bearings: the journal
// velocities are algebraic unknowns of the DAE.
CaseSpec laval() {
  const Eigen::Matrix2d k_left = (Eigen::Matrix2d() << 2e6, 3e5, -3e5, 2.5e6).finished();
  const Eigen::Matrix2d c_left = (Eigen::Matrix2d() << 800.0, 0.0, 0.0, 900.0).finished();
  return test::laval_case(
      {.name = "laval-linear",
       .left_bearing = test::laval_linear_bearing(k_left, c_left),
       .right_bearing = test::laval_linear_bearing(2e6 * Eigen::Matrix2d::Identity(),
                                                   800.0 * Eigen::Matrix2d::Identity()),
       .runup = R"(profile = "constant"
speed_start = 150
duration = 0.4
sample_rate = 20000
rtol = 1e-8
atol = 1e-12
)"});
}

struct Harmonic {
  Eigen::VectorXd static_part;
  Eigen::VectorXcd amplitude;
};

Harmonic harmonic_response(const Model& m) {
  const double omega = 2.0 * kPi * m.spec.runup.speed_start_hz;
  const int n = m.num_positions;
  Eigen::MatrixXd k = Eigen::MatrixXd(m.stiffness), c = Eigen::MatrixXd(m.damping) + omega * Eigen::MatrixXd(m.gyroscopic);
  for (const BearingSpec& b : m.spec.bearings) {
    const int d = m.rotor.nodes[b.node].first_dof;
    k.block<2, 2>(d, d) += b.linear.stiffness;
    c.block<2, 2>(d, d) += b.linear.damping;
  }
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
  for (const UnbalanceSpec& u : m.spec.rotor.unbalance) {
    const int d = m.rotor.nodes[u.node].first_dof;
    const cd force = u.mass * u.radius * omega * omega * std::polar(1.0, u.phase);
    f(d) += force;
    f(d + 1) += cd(0.0, -1.0) * force;
  }
  const Eigen::MatrixXcd dyn = k.cast<cd>() - omega * omega * Eigen::MatrixXd(m.mass).cast<cd>() +
                               cd(0.0, omega) * c.cast<cd>();
  return {k.partialPivLu().solve(m.static_load), dyn.partialPivLu().solve(f)};
}

// Least-squares fit y = c0 + a cos(Omega t) + b sin(Omega t) over rows [first, last):
// returns c0 and X = a - i b (so that y = c0 + Re(X e^{i Omega t})).
std::pair<double, cd> fit(const Recording& r, int channel, double omega, std::size_t first, std::size_t last) {
  Eigen::MatrixXd a(last - first, 3);
  Eigen::VectorXd y(last - first);
  for (std::size_t i = first; i < last; ++i) {
    const double t = r.value(i, 0);
    a.row(i - first) << 1.0, std::cos(omega * t), std::sin(omega * t);
    y(i - first) = r.value(i, channel);
  }
  const Eigen::Vector3d p = a.colPivHouseholderQr().solve(y);
  return {p(0), cd(p(1), -p(2))};
}

void expect_steady_response(const CaseSpec& spec, const std::vector<std::string>& channels) {
  const Model model = build_model(spec);
  const Harmonic ref = harmonic_response(model);
  RunupOptions o = test::quiet();
  o.settle_time = 0.0;  // start at rest: the transient is part of the recording
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const double omega = 2.0 * kPi * model.spec.runup.speed_start_hz;
  const double period = 2.0 * kPi / omega, rate = model.spec.runup.sample_rate;
  // Fit over the last 10 whole periods and, as a check that the free transient has decayed,
  // over the 10 periods before them.
  const std::size_t n = r.recording.num_rows();
  const std::size_t span = static_cast<std::size_t>(std::lround(10.0 * period * rate));
  for (const std::string& name : channels) {
    const int ch = r.recording.index(name);
    const int dof = [&] {
      for (const RotorNode& node : model.rotor.nodes)
        if (name == node.label + ".y") return node.first_dof;
        else if (name == node.label + ".z") return node.first_dof + 1;
      return -1;
    }();
    ASSERT_GE(dof, 0) << name;
    const auto [c_last, x_last] = fit(r.recording, ch, omega, n - span, n);
    const auto [c_prev, x_prev] = fit(r.recording, ch, omega, n - 2 * span, n - span);
    const cd x_ref = ref.amplitude(dof);
    // Transient gone: successive fits agree to 1e-5 of the amplitude.
    EXPECT_LT(std::abs(x_last - x_prev), 1e-5 * std::abs(x_ref)) << name;
    // Complex relative error 1e-5 bounds the amplitude error by 1e-5 and the phase error by
    // 1e-5 rad (1 % is what a run-up needs): BDF's global error at rtol = 1e-8 over ~100
    // periods is of order 100 rtol = 1e-6 (seen: 2e-8 and 2e-7); a 10-period least-squares
    // fit of an exactly periodic signal is exact up to rounding.
    EXPECT_LT(std::abs(x_last - x_ref), 1e-5 * std::abs(x_ref))
        << name << ": run-up |X| = " << std::abs(x_last) << ", arg " << std::arg(x_last)
        << "; harmonic |X| = " << std::abs(x_ref) << ", arg " << std::arg(x_ref);
    EXPECT_NEAR(c_last, ref.static_part(dof), 1e-5 * (std::abs(ref.static_part(dof)) + std::abs(x_ref)))
        << name;
  }
}

TEST(UnbalanceResponse, FlexibleGyroscopicRotorInCrossCoupledLinearBearings) {
  expect_steady_response(read_case_string(kFlexibleRotor, "flexible-linear.toml"),
                         {"node 3.y", "node 3.z", "node 1.y", "node 5.z"});
}

TEST(UnbalanceResponse, LavalRotorWithMasslessJournals) {
  expect_steady_response(laval(), {"disk.y", "disk.z", "journal_left.y", "journal_right.z"});
}

}  // namespace
}  // namespace whirl
