// Speed profiles (model/speed_profile.h): the closed forms of speed, acceleration and
// angle. References: paper eq. (A1) for the cosine ramp; the angle is checked against an
// independent composite Simpson quadrature of speed(t) and the acceleration against a
// central difference of speed(t).
#include "model/speed_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Composite Simpson rule on [a, b] with 2 m panels.
template <class F>
double simpson(F f, double a, double b, int m = 2000) {
  const double h = (b - a) / (2 * m);
  double sum = f(a) + f(b);
  for (int i = 1; i < 2 * m; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

RunupSpec ramp(SpeedProfileKind kind) {
  RunupSpec s;
  s.profile = kind;
  s.speed_start_hz = 100.0;
  s.speed_end_hz = 2100.0;
  s.hold = 2.0;
  s.ramp_end = 12.0;
  return s;
}

// What a run of a given duration reaches: the linear ramp 100 -> 2100 Hz over 2..12 s is at
// 900 Hz at 6 s; a table run-down between its knots; the cosine ramp by eq. (A1).
TEST(SpeedProfile, ReachedSpeedsStopAtTheDuration) {
  const SpeedProfile linear(ramp(SpeedProfileKind::kLinear));
  EXPECT_NEAR(linear.reached_speeds_hz(6.0).first, 100.0, 1e-9);
  EXPECT_NEAR(linear.reached_speeds_hz(6.0).second, 900.0, 1e-9);
  EXPECT_NEAR(linear.reached_speeds_hz(1.0).second, 100.0, 1e-9);
  EXPECT_NEAR(linear.reached_speeds_hz(30.0).second, 2100.0, 1e-9);
  const SpeedProfile cosine(ramp(SpeedProfileKind::kCosine));
  EXPECT_NEAR(cosine.reached_speeds_hz(7.0).second, 1100.0, 1e-9);
  RunupSpec down;
  down.profile = SpeedProfileKind::kTable;
  down.table_times = {0.0, 1.0, 3.0};
  down.table_speeds_hz = {300.0, 500.0, 100.0};
  const SpeedProfile table(down);
  EXPECT_NEAR(table.reached_speeds_hz(2.0).first, 300.0, 1e-9);
  EXPECT_NEAR(table.reached_speeds_hz(2.0).second, 500.0, 1e-9);
  EXPECT_NEAR(table.reached_speeds_hz(3.0).first, 100.0, 1e-9);
}

TEST(SpeedProfile, CosineFollowsEquationA1) {
  const SpeedProfile p(ramp(SpeedProfileKind::kCosine));
  EXPECT_DOUBLE_EQ(p.speed(0.0), kTwoPi * 100.0);
  EXPECT_DOUBLE_EQ(p.speed(1.9), kTwoPi * 100.0);
  // Mid-ramp: cos(pi/2) = 0, so the speed is the mean of both ends.
  EXPECT_NEAR(p.speed(7.0), kTwoPi * 1100.0, 1e-9);
  EXPECT_NEAR(p.speed(4.5), kTwoPi * (100.0 + 0.5 * 2000.0 * (1.0 - std::cos(std::numbers::pi * 0.25))), 1e-9);
  EXPECT_DOUBLE_EQ(p.speed(12.0), kTwoPi * 2100.0);
  EXPECT_DOUBLE_EQ(p.speed(20.0), kTwoPi * 2100.0);
  EXPECT_DOUBLE_EQ(p.max_speed(), kTwoPi * 2100.0);
  EXPECT_TRUE(p.breakpoints().empty());  // C1 everywhere
}

// Simpson on the pieces between the times where the speed has a kink (t_B, t_C, table
// knots), so its error is h^4 max|d4w/dt4| / 180 per unit time with h <= 15 s / 4000: below
// 1e-10 relative for these profiles; 1e-9 leaves room for rounding in the sums.
void expect_angle_is_integral(const SpeedProfile& p, double t, std::vector<double> kinks) {
  kinks.push_back(0.0);
  kinks.push_back(t);
  std::sort(kinks.begin(), kinks.end());
  double reference = 0.0;
  for (std::size_t i = 0; i + 1 < kinks.size(); ++i)
    if (kinks[i] < t && kinks[i + 1] > kinks[i])
      reference += simpson([&](double s) { return p.speed(s); }, kinks[i], std::min(kinks[i + 1], t));
  EXPECT_NEAR(p.angle(t), reference, 1e-9 * std::abs(reference) + 1e-9) << "t = " << t;
}

void expect_acceleration_is_derivative(const SpeedProfile& p, double t) {
  const double h = 1e-6;
  const double reference = (p.speed(t + h) - p.speed(t - h)) / (2.0 * h);
  // Central difference error ~ h^2 |w'''| and rounding ~ 1e-16 |w| / h: both < 1e-4 rad/s^2.
  EXPECT_NEAR(p.acceleration(t), reference, 1e-4 + 1e-8 * std::abs(reference)) << "t = " << t;
}

TEST(SpeedProfile, AngleIsTheIntegralOfSpeed) {
  RunupSpec table;
  table.profile = SpeedProfileKind::kTable;
  table.table_times = {0.0, 1.0, 3.0, 3.5};
  table.table_speeds_hz = {50.0, 50.0, 400.0, 300.0};
  const std::vector<double> ramp_kinks = {2.0, 12.0};
  for (double t : {0.5, 2.0, 3.3, 7.0, 11.9, 12.0, 14.5}) {
    expect_angle_is_integral(SpeedProfile(ramp(SpeedProfileKind::kCosine)), t, ramp_kinks);
    expect_angle_is_integral(SpeedProfile(ramp(SpeedProfileKind::kLinear)), t, ramp_kinks);
    expect_angle_is_integral(SpeedProfile(table), t, table.table_times);
    expect_angle_is_integral(SpeedProfile::constant(123.0), t, {});
  }
  RunupSpec late;  // the first speed is held until the first knot
  late.profile = SpeedProfileKind::kTable;
  late.table_times = {0.5, 2.0};
  late.table_speeds_hz = {10.0, 20.0};
  for (double t : {0.3, 1.0, 3.0}) expect_angle_is_integral(SpeedProfile(late), t, late.table_times);
}

TEST(SpeedProfile, AccelerationIsTheDerivativeOfSpeed) {
  RunupSpec table;
  table.profile = SpeedProfileKind::kTable;
  table.table_times = {0.0, 1.0, 3.0};
  table.table_speeds_hz = {50.0, 80.0, 20.0};
  for (const SpeedProfile& p : {SpeedProfile(ramp(SpeedProfileKind::kCosine)),
                                SpeedProfile(ramp(SpeedProfileKind::kLinear)), SpeedProfile(table)})
    for (double t : {0.5, 1.5, 2.5, 4.0, 7.0, 11.0, 13.0}) expect_acceleration_is_derivative(p, t);
}

TEST(SpeedProfile, LinearRampAndTable) {
  const SpeedProfile lin(ramp(SpeedProfileKind::kLinear));
  EXPECT_NEAR(lin.speed(4.5), kTwoPi * 600.0, 1e-9);
  EXPECT_NEAR(lin.acceleration(4.5), kTwoPi * 200.0, 1e-9);
  EXPECT_EQ(lin.breakpoints(), (std::vector<double>{2.0, 12.0}));

  RunupSpec t;
  t.profile = SpeedProfileKind::kTable;
  t.table_times = {0.0, 2.0, 4.0};
  t.table_speeds_hz = {10.0, 30.0, 20.0};
  const SpeedProfile p(t);
  EXPECT_NEAR(p.speed(1.0), kTwoPi * 20.0, 1e-12);
  EXPECT_NEAR(p.speed(3.0), kTwoPi * 25.0, 1e-12);
  EXPECT_NEAR(p.speed(9.0), kTwoPi * 20.0, 1e-12);
  EXPECT_NEAR(p.max_speed(), kTwoPi * 30.0, 1e-12);
  // Angle at 4 s: trapezoids 2 * (10 + 30) / 2 + 2 * (30 + 20) / 2 = 90 revolutions.
  EXPECT_NEAR(p.angle(4.0), kTwoPi * 90.0, 1e-9);
}

TEST(SpeedProfile, HoldsTheStartSpeedBeforeTimeZero) {
  const SpeedProfile p(ramp(SpeedProfileKind::kCosine));
  EXPECT_DOUBLE_EQ(p.speed(-0.3), kTwoPi * 100.0);
  EXPECT_NEAR(p.angle(-0.3), -0.3 * kTwoPi * 100.0, 1e-12);
}

TEST(SpeedProfile, RejectsBadInputNamingTheField) {
  RunupSpec s = ramp(SpeedProfileKind::kCosine);
  s.ramp_end = 1.0;
  try {
    SpeedProfile p(s);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("runup.ramp_end"), std::string::npos) << e.what();
  }
  RunupSpec t;
  t.profile = SpeedProfileKind::kTable;
  t.table_times = {0.0, 2.0, 1.0};
  t.table_speeds_hz = {1.0, 2.0, 3.0};
  EXPECT_THROW(SpeedProfile{t}, std::invalid_argument);
  t.table_times = {0.0, 1.0};
  EXPECT_THROW(SpeedProfile{t}, std::invalid_argument);
  RunupSpec n = ramp(SpeedProfileKind::kLinear);
  n.speed_start_hz = -1.0;
  EXPECT_THROW(SpeedProfile{n}, std::invalid_argument);
}

}  // namespace
}  // namespace whirl
