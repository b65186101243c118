// Shooting and Floquet multipliers (stability/periodic_orbit.h) on the Hopf normal form with a
// quintic saturation, in Cartesian coordinates (Kuznetsov, Elements of Applied Bifurcation
// Theory, 3rd ed., Sec. 3.5 and 8.2 for the Bautin form):
//   r' = r (mu + a r^2 - r^4),  theta' = omega + b r^2.
// Its cycles have s = r^2 with mu + a s - s^2 = 0, period 2 pi / (omega + b s), and the
// non-trivial multiplier exp(T d(r')/dr) = exp(2 s (a - 2 s) T). With a = -1 the Hopf point
// mu = 0 is supercritical; with a = +1 it is subcritical, its branch folding at mu = -a^2/4.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "stability/periodic_orbit.h"

namespace whirl {
namespace {

constexpr double kOmega = 2.0 * std::numbers::pi, kTwist = 0.5;

// The normal form's flow by classical RK4 with a fixed number of steps per integration, so
// that x(T) is a smooth function of x(0), T and mu (error ~ (T/N)^4, below 1e-11 here).
class HopfNormalForm : public AutonomousFlow {
 public:
  HopfNormalForm(double mu, double a) : mu_(mu), a_(a) {}
  int dimension() const override { return 2; }
  Eigen::VectorXd scale() const override { return Eigen::Vector2d(1.0, 1.0); }
  double parameter() const override { return mu_; }
  void set_parameter(double mu) override { mu_ = mu; }
  void advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end, Eigen::VectorXd& rate_end) override {
    constexpr int kSteps = 4000;
    const double h = period / kSteps;
    Eigen::Vector2d x = x0;
    for (int k = 0; k < kSteps; ++k) {
      const Eigen::Vector2d k1 = rate(x), k2 = rate(x + 0.5 * h * k1), k3 = rate(x + 0.5 * h * k2),
                            k4 = rate(x + h * k3);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    x_end = x;
    rate_end = rate(x);
  }

 private:
  Eigen::Vector2d rate(const Eigen::Vector2d& x) const {
    const double r2 = x.squaredNorm(), g = mu_ + a_ * r2 - r2 * r2, w = kOmega + kTwist * r2;
    return {g * x(0) - w * x(1), w * x(0) + g * x(1)};
  }
  double mu_, a_;
};

double cycle_period(double s) { return 2.0 * std::numbers::pi / (kOmega + kTwist * s); }
double nontrivial_multiplier(double s, double a) { return std::exp(2.0 * s * (a - 2.0 * s) * cycle_period(s)); }

// The FD monodromy's error is ~ difference_step (1e-5) times the flow's curvature.
constexpr double kMultiplierTolerance = 1e-4;

TEST(PeriodicOrbit, SupercriticalCycleAtFixedParameter) {
  const double mu = 0.1, a = -1.0, s = (a + std::sqrt(a * a + 4.0 * mu)) / 2.0;
  HopfNormalForm flow(mu, a);
  // Phase condition y(0) = 0; start off the cycle in amplitude and period (by 5 %, as a
  // settle's estimate: 20 % off, Newton closes x(T) = x(0) at the origin instead).
  const PeriodicOrbit orbit = shoot_periodic_orbit(flow, Eigen::Vector2d(0.5, 0.0), 1.05, {{{1, 0.0}}, false});
  ASSERT_EQ(orbit.status, ShootingStatus::kConverged) << orbit.message;
  EXPECT_NEAR(orbit.x0(0), std::sqrt(s), 1e-8);
  EXPECT_NEAR(orbit.period, cycle_period(s), 1e-8);
  const FloquetMultipliers f = floquet_multipliers(orbit.monodromy, orbit.period);
  EXPECT_LT(f.trivial_distance, kMultiplierTolerance);
  ASSERT_EQ(f.nontrivial.size(), 1u);
  EXPECT_NEAR(std::abs(f.nontrivial[0]), nontrivial_multiplier(s, a), kMultiplierTolerance);
  EXPECT_NEAR(f.exponents[0], 2.0 * s * (a - 2.0 * s), kMultiplierTolerance / orbit.period);
  EXPECT_TRUE(f.stable);
}

// The amplitude fixed at x(0) = A (with y(0) = 0), mu solved for: the branch through its
// fold, unstable below it and stable beyond.
TEST(PeriodicOrbit, SubcriticalBranchByAmplitudeThroughTheFold) {
  const double a = 1.0;
  HopfNormalForm flow(-0.05, a);
  for (double amplitude : {0.3, 0.6, 0.9}) {
    const double s = amplitude * amplitude;
    const PeriodicOrbit orbit =
        shoot_periodic_orbit(flow, Eigen::Vector2d(amplitude, 0.0), 1.0, {{{1, 0.0}, {0, amplitude}}, true});
    ASSERT_EQ(orbit.status, ShootingStatus::kConverged) << orbit.message << " at A = " << amplitude;
    EXPECT_NEAR(orbit.parameter, -a * s + s * s, 1e-8) << "A = " << amplitude;
    EXPECT_NEAR(orbit.period, cycle_period(s), 1e-8);
    const FloquetMultipliers f = floquet_multipliers(orbit.monodromy, orbit.period);
    EXPECT_LT(f.trivial_distance, kMultiplierTolerance);
    EXPECT_NEAR(std::abs(f.nontrivial[0]), nontrivial_multiplier(s, a), kMultiplierTolerance * nontrivial_multiplier(s, a));
    EXPECT_EQ(f.stable, s > a / 2.0) << "A = " << amplitude;  // the fold is at s = a / 2
  }
}

TEST(PeriodicOrbit, TellsTheEquilibriumFromACycle) {
  HopfNormalForm flow(-0.1, -1.0);  // below a supercritical Hopf point: no cycle, only the origin
  const PeriodicOrbit orbit = shoot_periodic_orbit(flow, Eigen::Vector2d(0.1, 0.0), 1.0, {{{1, 0.0}}, false});
  EXPECT_EQ(orbit.status, ShootingStatus::kEquilibrium) << orbit.message;
}

// The normal form that sets a stop flag during its k-th integration (as Ctrl-C would).
class StoppedNormalForm : public HopfNormalForm {
 public:
  StoppedNormalForm(int stop_at, std::atomic<bool>& stop) : HopfNormalForm(0.1, -1.0), stop_at_(stop_at), stop_(stop) {}
  void advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end, Eigen::VectorXd& rate_end) override {
    if (++integrations == stop_at_) stop_ = true;
    HopfNormalForm::advance(x0, period, x_end, rate_end);
  }
  int integrations = 0;

 private:
  int stop_at_;
  std::atomic<bool>& stop_;
};

// A stop inside a shooting ends it before the next integration: in the monodromy's
// differences (2nd), and at the start of a Newton step (4th: start, 2 differences, step).
TEST(PeriodicOrbit, AStopEndsTheShootingBeforeTheNextIntegration) {
  for (int stop_at : {2, 4}) {
    std::atomic<bool> stop = false;
    StoppedNormalForm flow(stop_at, stop);
    ShootingOptions options;
    options.stop = &stop;
    const PeriodicOrbit orbit = shoot_periodic_orbit(flow, Eigen::Vector2d(0.5, 0.0), 1.05, {{{1, 0.0}}, false}, options);
    EXPECT_EQ(orbit.status, ShootingStatus::kInterrupted) << orbit.message;
    EXPECT_EQ(flow.integrations, stop_at);
    EXPECT_EQ(orbit.x0.size(), 2);  // the last iterate is kept
  }
}

TEST(PeriodicOrbit, RefusesAMissingPhaseCondition) {
  HopfNormalForm flow(0.1, -1.0);
  EXPECT_THROW(shoot_periodic_orbit(flow, Eigen::Vector2d(0.5, 0.0), 1.0, {{}, false}), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
