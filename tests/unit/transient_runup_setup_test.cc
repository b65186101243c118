// What the run-up (transient/runup.h) sets up before it integrates, seen through run_runup:
// the Jacobian's ring-angle column (a ring whose loads depend on its angle), the velocity
// tolerances' frequency omega_v (transient/runup_tolerances.h: the massless DOFs condensed
// statically, by a pseudo-inverse where their stiffness block K_ZZ is singular, and
// RunupOptions::massless_mass left out), and the error when a singular K_ZZ couples to the
// DOFs with mass.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bearing/bearing.h"
#include "io/case_reader.h"
#include "support/floating_ring_case.h"
#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A ring bearing whose ring is held at an angle by a stiff torsional spring kappa (N m/rad)
// and dragged towards half the shaft speed by a viscous torque beta (N m s):
//   T = -beta (w - Omega / 2) - kappa theta;
// laterally springs of 1e6 N/m and dampers of 100 N s/m journal-ring and ring-housing.
// With J_R = 0 the ring speed is algebraic, w = Omega / 2 - (kappa / beta) theta, so the
// angle relaxes as theta' = Omega / 2 - lambda theta, lambda = kappa / beta, to Omega / (2 lambda).
// drop_angle_column: coefficients() returns a zero ring-angle column (what a Jacobian without
// it sees).
class AngleSpringRing final : public Bearing {
 public:
  AngleSpringRing(double kappa, double beta, bool drop_angle_column)
      : Bearing("frb"), kappa_(kappa), beta_(beta), drop_(drop_angle_column) {}
  int num_positions() const override { return 4; }
  bool has_ring() const override { return true; }
  bool loads_depend_on_ring_angle() const override { return true; }
  std::vector<double> clearances() const override { return {12.5e-6, 35e-6}; }
  std::unique_ptr<BearingWorkspace> make_workspace() const override {
    return std::make_unique<BearingWorkspace>();
  }
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace&) const override {
    const Eigen::Vector2d inner = -1e6 * (in.position.head<2>() - in.position.tail<2>()) -
                                  100.0 * (in.velocity.head<2>() - in.velocity.tail<2>());
    const Eigen::Vector2d outer = -1e6 * in.position.tail<2>() - 100.0 * in.velocity.tail<2>();
    BearingOutput out;
    out.force.head<2>() = inner;
    out.force.tail<2>() = outer - inner;
    out.ring_torque = -beta_ * (in.ring_speed - 0.5 * in.shaft_speed) - kappa_ * in.ring_angle;
    return out;
  }
  BearingCoefficients coefficients(const BearingInput& in, BearingWorkspace& ws,
                                   Differences differences = Differences::kCentral) const override {
    BearingCoefficients c = Bearing::coefficients(in, ws, differences);
    if (drop_) c.ring_angle.setZero();
    return c;
  }

 private:
  double kappa_, beta_;
  bool drop_;
};

// A 50 g journal in a floating ring (3 g, J_R = 0), constant 100 Hz, no gravity; the bearing
// object is replaced by the test's.
Model ring_model() {
  return build_model(read_case_string(test::kFloatingRingCase, "angle-spring-ring.toml",
                                      {"runup.speed_start=100", "runup.duration=0.01",
                                       "runup.sample_rate=2000", "runup.rtol=1e-6"}));
}

// The ring-angle column must reach IDA's Newton matrix, in the ring-speed row with its sign.
// Linearized, the rows of (w, theta) are  beta dw + kappa dtheta  and  -dw + cj dtheta
// (cj = alpha / h, alpha the BDF coefficient, 1 ... 2.28 for orders 1 ... 5). Without the
// kappa entry the modified Newton iteration matrix I - J_approx^-1 J has the eigenvalue
// kappa / (beta cj) = lambda h / alpha: it diverges for h > alpha / lambda, which holds IDA
// to steps of ~1 / lambda. lambda = 1e6 1/s here; with the column the angle's transient
// (1 us) is over in a few steps and the rest runs at the sample spacing 5e-4 s
// (IDASetMaxStep). The contrast run drops the column to show that the step count sees it
// (docs/numerics.md, "Ring-angle column of the run-up Newton matrix").
TEST(RunupSetup, RingAngleColumnEntersTheNewtonMatrix) {
  Model model = ring_model();
  const double kappa = 1.0, beta = 1e-6, lambda = kappa / beta;
  model.bearings[0].bearing = std::make_unique<AngleSpringRing>(kappa, beta, false);
  RunupOptions o = test::quiet();
  o.settle_time = 0.0;
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  // The relaxed angle Omega / (2 lambda) and ring speed 0 (the spring holds the ring), to
  // ten times rtol = 1e-6 and ten times the ring speed's absolute tolerance rtol * Omega (the
  // equations are linear: once the transient has decayed, BDF keeps the fixed point).
  const double omega = kTwoPi * 100.0;
  EXPECT_NEAR(r.final_state.ring_angle(0), omega / (2.0 * lambda), 1e-5 * omega / (2.0 * lambda));
  EXPECT_NEAR(r.final_state.ring_speed(0), 0.0, 1e-5 * omega);
  EXPECT_LT(r.statistics.steps, 500) << r.statistics.nonlinear_convergence_failures;

  model.bearings[0].bearing = std::make_unique<AngleSpringRing>(kappa, beta, true);
  o.runup = model.spec.runup;
  o.runup->duration = 0.001;  // >= 1e3 steps already
  const RunupResult without = run_runup(model, o);
  ASSERT_EQ(without.status, RunupStatus::kCompleted) << without.message;
  EXPECT_GT(without.statistics.steps, 1000);
}

// Disk (m = 0.1 kg, node 0) on a spring k_g = 1e6 N/m to ground and a spring k = 3e6 N/m to
// a massless journal (node 1) in a short film (paper App. A.1's Laval film); with
// free_journal, a second massless journal (node 2) in the same film and without any spring:
// held by its film only. K_ZZ over the massless DOFs is diag(k, k) or diag(k, k, 0, 0),
// singular. Static condensation (Guyan) keeps k + k_g - k k^+ k = k_g at the disk either way,
// i.e. omega = sqrt(k_g / m) = 3162.3 rad/s (a single-DOF oscillator), above the top shaft
// speed 2 pi 100 Hz = 628 rad/s; without the condensation it would be sqrt((k + k_g) / m).
std::string chain_case(bool free_journal) {
  const std::string film = test::laval_film_bearing();
  return fmt::format(R"(
[case]
name = "massless-chain"
[rotor]
gravity = [0.0, -9.81]
[[rotor.nodes]]
name = "disk"
x = 0.0
mass = 0.1
[[rotor.nodes]]
name = "journal"
x = 0.05
mass = 0.0
{}[[rotor.springs]]
between = ["disk", "ground"]
stiffness = 1e6
[[rotor.springs]]
between = ["disk", "journal"]
stiffness = 3e6
[[bearings]]
name = "left"
at = "journal"
{}{}[runup]
profile = "constant"
speed_start = 100
duration = 0.02
sample_rate = 5000
)", free_journal ? "[[rotor.nodes]]\nname = \"free\"\nx = 0.1\nmass = 0.0\n" : "", film,
                     free_journal ? std::string("[[bearings]]\nname = \"right\"\nat = \"free\"\n") + film : "");
}

Model chain_model(bool free_journal) {
  return build_model(read_case_string(chain_case(free_journal), "massless-chain.toml"));
}

TEST(RunupSetup, JournalHeldByItsFilmOnlyRunsWithTheCondensedFrequency) {
  const Model model = chain_model(true);
  const RunupResult r = run_runup(model, test::quiet());
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  // The condensation is exact (a 1-DOF eigenproblem): 1e-12 relative is rounding.
  EXPECT_NEAR(r.statistics.velocity_tolerance_frequency, std::sqrt(1e6 / 0.1), 1e-12 * std::sqrt(1e7));
  // Nothing loads the free journal (no mass, no spring): its film's force balance holds it
  // at the bearing centre, where it started.
  const int free_y = model.rotor.nodes[2].first_dof;
  EXPECT_EQ(r.final_state.q(free_y), 0.0);
  EXPECT_EQ(r.final_state.q(free_y + 1), 0.0);
  // The disk sags under its weight, by less than on k_g alone (the film carries a share).
  const double sag = -r.final_state.q(model.rotor.nodes[0].first_dof + 1);
  EXPECT_GT(sag, 0.0);
  EXPECT_LT(sag, 0.1 * 9.81 / 1e6);
}

// massless_mass makes the DAE an ODE but must not move the tolerances: added before the
// condensation it would put modes at sqrt(k / m) (here sqrt(3e6 / 1e-5) = 5.5e5 rad/s on
// the journal) into omega_v and loosen every non-film velocity tolerance 170 times. With
// K_ZZ nonsingular and singular alike.
TEST(RunupSetup, MasslessMassLeavesTheTolerancesAlone) {
  for (const bool free_journal : {false, true}) {
    SCOPED_TRACE(free_journal ? "with the free journal" : "without the free journal");
    const Model model = chain_model(free_journal);
    RunupOptions o = test::quiet();
    o.runup = model.spec.runup;
    o.runup->duration = 0.002;
    const RunupResult dae = run_runup(model, o);
    o.massless_mass = 1e-5;
    const RunupResult ode = run_runup(model, o);
    ASSERT_EQ(dae.status, RunupStatus::kCompleted) << dae.message;
    ASSERT_EQ(ode.status, RunupStatus::kCompleted) << ode.message;
    EXPECT_NEAR(dae.statistics.velocity_tolerance_frequency, std::sqrt(1e7), 1e-12 * std::sqrt(1e7));
    EXPECT_EQ(ode.statistics.velocity_tolerance_frequency, dae.statistics.velocity_tolerance_frequency);
  }
}

// K_ZZ singular and the coupling K_MZ not zero on its null space: K is then not positive
// semidefinite and no static condensation exists. The case reader admits only springs of
// k >= 0 and beams (K always semidefinite), so the model's K is edited here: the free
// journal's y is coupled to the disk's y by an off-diagonal 1e5 N/m (its K_ZZ entry stays 0).
TEST(RunupSetup, SingularMasslessBlockCoupledToTheMassesIsAnError) {
  Model model = chain_model(true);
  const int disk_y = model.rotor.nodes[0].first_dof, free_y = model.rotor.nodes[2].first_dof;
  model.stiffness.coeffRef(disk_y, free_y) += 1e5;
  model.stiffness.coeffRef(free_y, disk_y) += 1e5;
  try {
    run_runup(model, test::quiet());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const char* part : {"massless DOFs is singular", "no static condensation"})
      EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace whirl
