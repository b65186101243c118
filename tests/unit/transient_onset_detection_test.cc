// Whirl onset detection (transient/onset_detection.h) on a synthetic run-up signal whose
// events are known by construction: the running speed rises linearly 100 -> 1000 Hz in
// 10 s with a synchronous (unbalance) component; a subsynchronous whirl of 150 Hz appears
// at 4.0 s, jumps to 230 Hz at 6.5 s (a new peak family) and vanishes at 8.0 s.
#include "transient/onset_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRate = 5000.0;      // Hz
constexpr double kThreshold = 1e-6;   // m, e.g. 0.01 x a 100 um clearance

struct Synthetic {
  std::vector<double> x, speed_hz;
};

Synthetic runup_signal() {
  Synthetic s;
  double sub_phase = 0.0;
  for (int i = 0; i < static_cast<int>(10.0 * kRate); ++i) {
    const double t = i / kRate;
    const double speed = 100.0 + 90.0 * t;
    const double angle = 2.0 * kPi * (100.0 * t + 45.0 * t * t);  // integral of the speed
    double x = 2e-5 + 2.0 * kThreshold * std::sin(angle);         // offset + unbalance (1X)
    const double f_sub = t < 6.5 ? 150.0 : 230.0;
    sub_phase += 2.0 * kPi * f_sub / kRate;
    if (t >= 4.0 && t < 8.0) x += 5.0 * kThreshold * std::sin(sub_phase);
    s.x.push_back(x);
    s.speed_hz.push_back(speed);
  }
  return s;
}

TEST(OnsetDetection, FindsOnsetFrequencyJumpAndVanishOfASyntheticWhirl) {
  const Synthetic sig = runup_signal();
  SpectrogramSpec spec;  // paper Sec. 2.5 windows: 0.11 s shifted by 0.066 s
  const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, spec);
  OnsetOptions o;
  o.threshold = kThreshold;
  o.channel = "disk.y";
  const auto events = detect_whirls(s, o);
  ASSERT_EQ(events.size(), 3u);
  // Time resolution: the first window whose amplitude passes the threshold contains the
  // event, so its mid time is within half a window (0.055 s) of it. Frequency: within one
  // bin (1 / 0.11 s = 9.1 Hz); windows straddling an event hold a truncated sine.
  const double half_window = 0.5 * spec.window, bin = 1.0 / spec.window;
  EXPECT_EQ(events[0].kind, WhirlEventKind::kOnset);
  EXPECT_NEAR(events[0].time_s, 4.0, half_window);
  EXPECT_NEAR(events[0].speed_hz, 100.0 + 90.0 * events[0].time_s, 0.5);
  EXPECT_NEAR(events[0].frequency_hz, 150.0, bin);
  EXPECT_EQ(events[0].channel, "disk.y");
  EXPECT_EQ(events[1].kind, WhirlEventKind::kFrequencyChange);
  EXPECT_NEAR(events[1].time_s, 6.5, half_window);
  EXPECT_NEAR(events[1].frequency_hz, 230.0, bin);
  EXPECT_EQ(events[2].kind, WhirlEventKind::kVanish);
  EXPECT_NEAR(events[2].time_s, 8.0, half_window);
}

TEST(OnsetDetection, SubsynchronousPeakIgnoresTheRunningSpeedLine) {
  const Synthetic sig = runup_signal();
  const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, SpectrogramSpec{});
  OnsetOptions o;
  o.threshold = kThreshold;
  const auto peaks = subsynchronous_peaks(s, o);
  for (std::size_t j = 0; j < peaks.size(); ++j) {
    if (s.times[j] > 4.1 && s.times[j] < 6.4) {
      // Parabolic interpolation of a Hann peak is good to a few percent of a bin.
      EXPECT_NEAR(peaks[j].frequency_hz, 150.0, 0.1 / SpectrogramSpec{}.window) << s.times[j];
      // Amplitude within the Hann scalloping loss (<= 1.42 dB, factor 0.85) of 5 x threshold.
      EXPECT_GT(peaks[j].amplitude, 0.84 * 5.0 * kThreshold);
      EXPECT_LT(peaks[j].amplitude, 1.01 * 5.0 * kThreshold);
    }
    // Before the whirl only leakage of the 1X line (at >= 3 bins: Hann side lobes below
    // -31 dB of its 2 um) can fall into the band: far below the threshold.
    if (s.times[j] < 3.9) {
      EXPECT_LT(peaks[j].amplitude, 0.1 * kThreshold) << s.times[j];
    }
  }
}

TEST(OnsetDetection, StableSignalHasNoEvents) {
  Synthetic sig = runup_signal();
  for (std::size_t i = 0; i < sig.x.size(); ++i)
    sig.x[i] = 2e-5 + 2.0 * kThreshold * std::sin(2.0 * kPi * (100.0 + 45.0 * i / kRate) * i / kRate);
  const Spectrogram s = compute_spectrogram(sig.x, sig.speed_hz, kRate, SpectrogramSpec{});
  OnsetOptions o;
  o.threshold = kThreshold;
  EXPECT_TRUE(detect_whirls(s, o).empty());
  o.threshold = 0.0;
  EXPECT_THROW(detect_whirls(s, o), std::invalid_argument);
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

TEST(Orbit, TakesTheRevolutionsAroundTheFirstTimeTheSpeedIsReached) {
  // Speed 100 + 100 t Hz sampled at 10 kHz; 300 Hz is first reached at t = 2 s, where
  // 6 revolutions last 0.02 s: the orbit spans [1.99, 2.01] s.
  Recording r({{"time", "s"}, {"speed", "Hz"}, {"disk.y", "m"}, {"disk.z", "m"}});
  for (int i = 0; i <= 30000; ++i) {
    const double t = i * 1e-4;
    const std::vector<double> row = {t, 100.0 + 100.0 * t, std::cos(t), std::sin(t)};
    r.append(row);
  }
  const Orbit o = extract_orbit(r, "disk.y", "disk.z", 300.0, 6);
  ASSERT_FALSE(o.time.empty());
  EXPECT_NEAR(o.time.front(), 1.99, 1e-4 + 1e-12);
  EXPECT_NEAR(o.time.back(), 2.01, 1e-4 + 1e-12);
  EXPECT_EQ(o.time.size(), o.y.size());
  EXPECT_DOUBLE_EQ(o.y.front(), std::cos(o.time.front()));
  EXPECT_DOUBLE_EQ(o.z.back(), std::sin(o.time.back()));
  EXPECT_THROW(extract_orbit(r, "disk.y", "disk.z", 500.0, 6), std::invalid_argument);
  EXPECT_THROW(extract_orbit(r, "disk.y", "shaft.z", 300.0, 6), std::invalid_argument);
}

TEST(Orbit, RunDownTakesTheRevolutionsWhereTheSpeedFallsToIt) {
  // Speed 400 - 100 t Hz: 300 Hz is reached at t = 1 s (a test for >= took t = 0, the start).
  Recording r({{"time", "s"}, {"speed", "Hz"}, {"disk.y", "m"}, {"disk.z", "m"}});
  for (int i = 0; i <= 30000; ++i) {
    const double t = i * 1e-4;
    const std::vector<double> row = {t, 400.0 - 100.0 * t, std::cos(t), std::sin(t)};
    r.append(row);
  }
  const Orbit o = extract_orbit(r, "disk.y", "disk.z", 300.0, 6);
  ASSERT_FALSE(o.time.empty());
  EXPECT_NEAR(o.time.front(), 0.99, 1e-4 + 1e-12);
  EXPECT_NEAR(o.time.back(), 1.01, 1e-4 + 1e-12);
  EXPECT_THROW(extract_orbit(r, "disk.y", "disk.z", 450.0, 6), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
