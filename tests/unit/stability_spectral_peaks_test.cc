// The strongest frequencies of a sampled motion (stability/spectral_peaks.h) on closed-form
// signals: a two-tone motion with an irrational ratio, a cycle with harmonics only.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "stability/spectral_peaks.h"

namespace whirl {
namespace {

constexpr double kDt = 1e-4;   // s
constexpr int kSamples = 4000;  // 0.4 s: 2.5 Hz bins

std::vector<double> signal(double f1, double a1, double f2, double a2, double harmonic) {
  std::vector<double> x;
  for (int i = 0; i < kSamples; ++i) {
    const double t = i * kDt, w = 2 * std::numbers::pi;
    x.push_back(3.0 + a1 * std::cos(w * f1 * t) + a2 * std::cos(w * f2 * t + 0.4) + harmonic * std::cos(2 * w * f1 * t));
  }
  return x;
}

// Off-bin frequencies are located within a tenth of a bin.
TEST(SpectralPeaks, TwoIncommensurateTonesStrongestFirst) {
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  const MotionFrequencies f = motion_frequencies(signal(613.7, 1.0, 613.7 * golden, 0.3, 0.2), kDt);
  EXPECT_NEAR(f.resolution_hz, 2.5, 1e-12);
  EXPECT_NEAR(f.strongest_hz, 613.7, 0.25);
  EXPECT_NEAR(f.second_hz, 613.7 * golden, 0.25);  // not the stronger harmonic at 1227.4 Hz
}

TEST(SpectralPeaks, ACycleWithHarmonicsHasNoSecondFrequency) {
  const MotionFrequencies f = motion_frequencies(signal(421.1, 1.0, 0.0, 0.0, 0.3), kDt);
  EXPECT_NEAR(f.strongest_hz, 421.1, 0.25);
  EXPECT_EQ(f.second_hz, 0.0);
}

}  // namespace
}  // namespace whirl
