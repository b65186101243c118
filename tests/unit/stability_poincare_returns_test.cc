// The quasi-periodic test of Poincaré returns (stability/poincare_returns.h) on closed-form
// motions q(t) = (1 + m(t) cos(w2 t)) cos(w1 t): a torus when w2 / w1 is irrational, a
// period-2 orbit when it is 1/2, a cycle when m = 0, a transient settling onto the cycle
// when m decays.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stability/poincare_returns.h"

namespace whirl {
namespace {

constexpr double kW1 = 2.0 * std::numbers::pi;  // 1 s period
constexpr int kSamplesPerPeriod = 40, kPeriods = 30;

// Returns of the motion over kPeriods and a half (kPeriods maxima), with modulation depth m0 exp(-t / decay).
PoincareReturns returns_of(double w2, double m0, double decay = INFINITY) {
  std::vector<double> q, v;
  const double dt = 1.0 / kSamplesPerPeriod;
  for (int k = 0; k <= (2 * kPeriods + 1) * kSamplesPerPeriod / 2; ++k) {
    const double t = k * dt, m = m0 * std::exp(-t / decay), dm = -m / decay;
    const double envelope = 1.0 + m * std::cos(w2 * t), d_envelope = dm * std::cos(w2 * t) - m * w2 * std::sin(w2 * t);
    q.push_back(envelope * std::cos(kW1 * t));
    v.push_back(d_envelope * std::cos(kW1 * t) - envelope * kW1 * std::sin(kW1 * t));
  }
  return poincare_returns(q, v, dt);
}

constexpr double kAmplitude = 2.6;  // the range of q with m = 0.3

TEST(PoincareReturns, OneReturnPerPeriodAtTheMaxima) {
  const PoincareReturns r = returns_of(0.0, 0.0);
  ASSERT_EQ(r.times.size(), static_cast<std::size_t>(kPeriods));
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    EXPECT_NEAR(r.times[k], k + 1.0, 2e-3);  // v = -w1 sin(w1 t): down-crossings at t = k
    EXPECT_NEAR(r.positions[k], 1.0, 2e-3);
  }
}

TEST(PoincareReturns, ATorusIsQuasiPeriodic) {
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  const ReturnsVerdict v = classify_returns(returns_of(golden * kW1, 0.3).positions, kAmplitude);
  EXPECT_TRUE(v.quasi_periodic) << v.evidence;
  EXPECT_GT(v.spread, 0.15) << v.evidence;  // the returns fill 1 +- 0.3 (of 2.6)
}

TEST(PoincareReturns, ACycleIsNotQuasiPeriodic) {
  const ReturnsVerdict v = classify_returns(returns_of(0.0, 0.0).positions, 2.0);
  EXPECT_FALSE(v.quasi_periodic) << v.evidence;
  EXPECT_LT(v.spread, 1e-3);
}

TEST(PoincareReturns, APeriodTwoOrbitIsNotQuasiPeriodic) {
  const ReturnsVerdict v = classify_returns(returns_of(0.5 * kW1, 0.3).positions, kAmplitude);
  EXPECT_FALSE(v.quasi_periodic) << v.evidence;
  EXPECT_EQ(v.distinct_values, 2) << v.evidence;
  EXPECT_GT(v.spread, 0.15);  // spread alone would call it quasi-periodic
}

TEST(PoincareReturns, ASettlingTransientIsNotQuasiPeriodic) {
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  const ReturnsVerdict v = classify_returns(returns_of(golden * kW1, 0.3, 6.0).positions, kAmplitude);
  EXPECT_FALSE(v.quasi_periodic) << v.evidence;
  EXPECT_LT(v.step_ratio, 0.5) << v.evidence;
  EXPECT_GT(v.spread, 0.02);  // spread alone would call it quasi-periodic
}

TEST(PoincareReturns, TooFewReturnsTellNothing) {
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  std::vector<double> p = returns_of(golden * kW1, 0.3).positions;
  p.resize(5);
  EXPECT_FALSE(classify_returns(p, kAmplitude).quasi_periodic);
}

}  // namespace
}  // namespace whirl
