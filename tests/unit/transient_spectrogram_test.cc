// Spectrogram (transient/spectrogram.h) of synthetic signals. References: the DFT of a
// Hann-windowed sine (Harris 1978, "On the use of windows for harmonic analysis with the
// discrete Fourier transform", Proc. IEEE 66(1)): on a bin its single-sided amplitude,
// scaled by 2 / sum(w), equals the sine's amplitude; at an offset of d bins the peak bin
// shows A sinc(d) / (1 - d^2) (scalloping loss, 1.42 dB at d = 1/2).
#include "transient/spectrogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRate = 20000.0;  // Hz

struct Signal {
  std::vector<double> x, speed_hz;
};

// A sine on an offset and a drift (m/s: the static position moving on a ramp).
Signal sine(double amplitude, double frequency_hz, double duration, double offset = 0.0, double drift = 0.0) {
  Signal s;
  const int n = static_cast<int>(duration * kRate);
  for (int i = 0; i < n; ++i) {
    const double t = i / kRate;
    s.x.push_back(offset + drift * t + amplitude * std::sin(2.0 * kPi * frequency_hz * t + 0.3));
    s.speed_hz.push_back(100.0 + 10.0 * t);
  }
  return s;
}

int peak_bin(const Spectrogram& s, int window) {
  int best = 0;
  for (int k = 1; k < s.amplitude.cols(); ++k)
    if (s.amplitude(window, k) > s.amplitude(window, best)) best = k;
  return best;
}

SpectrogramSpec paper_windows() {  // paper Sec. 2.5: 0.11 s windows shifted by 0.6 x 0.11 s
  SpectrogramSpec spec;
  spec.window = 0.11;
  spec.shift = 0.066;
  return spec;
}

TEST(Spectrogram, SineOnABinHasItsAmplitudeAndFrequency) {
  const double df = kRate / std::lround(0.11 * kRate);  // 9.0909 Hz
  const double f = 17 * df;
  // The offset (a static eccentricity) and the drift are removed with the window's line.
  const Signal sig = sine(3e-6, f, 1.0, 4e-5, 2e-5);
  const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, paper_windows());
  ASSERT_GT(s.times.size(), 10u);
  EXPECT_NEAR(s.resolution_hz, df, 1e-12);
  for (std::size_t j = 0; j < s.times.size(); ++j) {
    EXPECT_EQ(peak_bin(s, static_cast<int>(j)), 17);
    // Exact but for the sine's own share of the fitted line, whose Hann leakage is below
    // 1e-5 of the amplitude at bin 17 (without the line's removal the drift leaks 4e-8 m).
    EXPECT_NEAR(s.amplitude(j, 17), 3e-6, 3e-11);
    // A Hann window spreads an on-bin sine over bins k +- 1 only, at half amplitude.
    EXPECT_NEAR(s.amplitude(j, 16), 1.5e-6, 3e-11);
    EXPECT_LT(s.amplitude(j, 20), 3e-11);
  }
}

TEST(Spectrogram, OffBinSineShowsTheHannScallopingLoss) {
  const double df = kRate / std::lround(0.11 * kRate);
  for (double d : {0.25, 0.5}) {
    const double f = (40 + d) * df;
    const Signal sig = sine(2e-6, f, 0.6);
    const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, paper_windows());
    const double expected = 2e-6 * std::sin(kPi * d) / (kPi * d) / (1.0 - d * d);
    for (std::size_t j = 0; j < s.times.size(); ++j) {
      const int k = peak_bin(s, static_cast<int>(j));
      // The peak is the nearest bin (either one at d = 1/2): within half a bin of f.
      EXPECT_LE(std::abs(s.frequencies_hz[k] - f), 0.5 * df + 1e-9);
      // The closed form holds for N -> infinity; N = 2200 changes it by O(1/N^2), and the
      // negative-frequency image adds leakage of order its side lobes at 80 bins (< 1e-6
      // relative): 1e-4 relative bounds both.
      EXPECT_NEAR(s.amplitude(j, k), expected, 1e-4 * expected) << "d = " << d;
    }
  }
}

TEST(Spectrogram, WindowTimesAndSpeeds) {
  const Signal sig = sine(1.0, 200.0, 1.0);
  const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, paper_windows(), 2.0);
  // Windows of 2200 samples every 1320 samples fit (20000 - 2200) / 1320 + 1 = 14 times.
  ASSERT_EQ(s.times.size(), 14u);
  for (std::size_t j = 0; j < s.times.size(); ++j) {
    const double mid = 2.0 + (j * 1320 + 1099.5) / kRate;
    EXPECT_NEAR(s.times[j], mid, 1e-12);
    // speed = 100 + 10 (t - 2) is linear in time: its window mean is its value at mid time.
    EXPECT_NEAR(s.speeds_hz[j], 100.0 + 10.0 * (mid - 2.0), 1e-9);
  }
}

TEST(Spectrogram, RejectsWindowsThatDoNotFit) {
  const Signal sig = sine(1.0, 200.0, 0.05);
  EXPECT_THROW(compute_spectrogram(sig.x, sig.speed_hz, kRate, paper_windows()), std::invalid_argument);
  SpectrogramSpec spec = paper_windows();
  spec.window = 0.01;
  spec.shift = 0.0;
  EXPECT_THROW(compute_spectrogram(sig.x, sig.speed_hz, kRate, spec), std::invalid_argument);
  std::vector<double> short_speed(10, 1.0);
  spec.shift = 0.005;
  EXPECT_THROW(compute_spectrogram(sig.x, short_speed, kRate, spec), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
