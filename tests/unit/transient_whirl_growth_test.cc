// Unit tests of measure_growth (transient/whirl_growth.h) on synthetic run-up signals: a
// whirl x = A0 exp(integral of s dt) cos(2 pi f t) whose growth rate s = a (speed - onset)
// rises through zero on a linear speed ramp, over a noise floor. The measured rates must
// follow s(t) and the lag-free onset the prescribed one; a signal that never grows has none.
#include "transient/whirl_growth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "transient/onset_detection.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRate = 2000.0;        // samples per second
constexpr double kStart = 100.0, kRamp = 20.0;  // Hz, Hz/s
constexpr double kOnset = 150.0;        // Hz: s = 0 there
constexpr double kSlope = 0.4;          // 1/s per Hz of speed above the onset

double speed(double t) { return kStart + kRamp * t; }
double rate(double t) { return kSlope * (speed(t) - kOnset); }

struct Signal {
  std::vector<double> x, speed_hz;
};

// A whirl at 0.45 x speed of amplitude a0 up to the onset and growing after it, plus white
// noise of rms `noise`.
Signal whirl_signal(double duration, double a0, double noise) {
  std::mt19937_64 generator(7);
  std::normal_distribution<double> gauss(0.0, noise);
  const double t_onset = (kOnset - kStart) / kRamp;
  Signal s;
  double phase = 0.0;
  for (int i = 0; i * (1.0 / kRate) <= duration; ++i) {
    const double t = i / kRate;
    // integral of s from t_onset to t: kSlope kRamp (t - t_onset)^2 / 2
    // the amplitude holds at a0 up to the onset, as a seeded run-up's noise response does
    const double growth = t > t_onset ? 0.5 * kSlope * kRamp * (t - t_onset) * (t - t_onset) : 0.0;
    phase += 2 * kPi * 0.45 * speed(t) / kRate;
    s.x.push_back(a0 * std::exp(growth) * std::cos(phase) + gauss(generator));
    s.speed_hz.push_back(speed(t));
  }
  return s;
}

WhirlGrowth measure(const Signal& signal) {
  SpectrogramSpec spec;
  spec.window = 0.2;
  spec.shift = 0.02;
  const Spectrogram s = compute_spectrogram(signal.x, signal.speed_hz, kRate, spec);
  OnsetOptions o;
  GrowthOptions g;
  g.clearance = 1.0;  // ceiling 0.1 (the signal's unit)
  return measure_growth(s, subsynchronous_peaks(s, o), g);
}

TEST(WhirlGrowth, RatesFollowTheGrowthAndTheOnsetIsItsZero) {
  const WhirlGrowth g = measure(whirl_signal(4.5, 1e-5, 1e-8));
  ASSERT_GE(g.samples.size(), 10u);
  EXPECT_DOUBLE_EQ(g.floor, 20 * g.seed_level);
  for (const GrowthSample& x : g.samples) {
    EXPECT_GT(x.amplitude, g.floor);
    EXPECT_LT(x.amplitude, g.ceiling);
    // The window-weighted exponential is exact for constant s; s changes by kSlope kRamp =
    // 8/s^2, which over the 0.2 s window bends ln A by a few thousandths of a unit.
    EXPECT_NEAR(x.rate_per_s, rate(x.time_s), 0.02 * rate(x.time_s) + 0.05) << "t = " << x.time_s;
  }
  ASSERT_TRUE(g.onset_speed_hz);
  EXPECT_NEAR(*g.onset_speed_hz, kOnset, 0.01 * kOnset);
  EXPECT_NEAR(g.rate_slope, kSlope, 0.02 * kSlope);
}

TEST(WhirlGrowth, NoGrowthWithoutAWhirl) {
  const WhirlGrowth g = measure(whirl_signal(4.5, 0.0, 1e-8));
  EXPECT_FALSE(g.onset_speed_hz);
  EXPECT_LT(g.samples.size(), 4u);
}

TEST(WhirlGrowth, BadOptionsAreRejected) {
  GrowthOptions o;
  EXPECT_THROW(measure_growth(Spectrogram{}, {}, o), std::invalid_argument);  // no clearance
}

}  // namespace
}  // namespace whirl
