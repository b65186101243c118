// Validation: the growth rate of the whirl measured in a seeded run-up (transient/
// whirl_growth.h) against the closed form, on the Jeffcott rotor with cross-coupled
// stiffness q Omega of cases/jeffcott_cross_coupled.toml (m = 10 kg, k = 1e6 N/m,
// c = 100 N s/m, q = 10 N s/m). With r = y + i z:
//   m r'' + c r' + (k - i q Omega) r = 0,  lambda = (-c + sqrt(c^2 - 4 m (k - i q Omega))) / (2 m)
// for the forward mode (the principal root), unstable from Omega = c omega_n / q (503.3 Hz).
// The run-up is a linear ramp through the onset with the default seeding perturbation at the
// disk; its measured growth rate must be Re lambda within 2 % where the seed's share is
// under 1 %, and its lag-free onset c omega_n / q within 1 %: both the zero of the straight
// rate line (whirl_growth.h) and verify's, the model's damping map from whirl's Campbell sweep
// shifted by the rates' offset (verify_onsets.h).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "io/case_reader.h"
#include "support/cli_run.h"
#include "support/runup_options.h"
#include "transient/onset_detection.h"
#include "stability/campbell.h"
#include "transient/runup.h"
#include "transient/steady_state_linearizer.h"
#include "transient/verify_onsets.h"
#include "transient/whirl_growth.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMass = 10.0, kStiffness = 1e6, kDamping = 100.0, kCross = 10.0;

double closed_form_real_part(double speed_hz) {
  const std::complex<double> d(kDamping * kDamping - 4 * kMass * kStiffness, 4 * kMass * kCross * kTwoPi * speed_hz);
  return (-kDamping + std::sqrt(d).real()) / (2 * kMass);
}

TEST(JeffcottRunupGrowth, GrowthRateIsReLambdaAndOnsetIsCOmegaNOverQ) {
  CaseSpec spec = read_case(test::source_case("jeffcott_cross_coupled.toml"), {});
  spec.runup.profile = SpeedProfileKind::kLinear;
  spec.runup.speed_start_hz = 400.0;
  spec.runup.speed_end_hz = 800.0;
  spec.runup.duration = spec.runup.ramp_end = 16.0;  // 25 Hz/s
  spec.runup.sample_rate = 500.0;
  spec.runup.perturbation.enabled = true;  // the default level, band and seed
  spec.spectrogram.window = 0.5;
  spec.spectrogram.shift = 0.05;
  spec.spectrogram.channel = "disk.y";
  const Model model = build_model(spec);
  RunupOptions options = test::quiet();
  options.settle_time = 0.0;
  const RunupResult r = run_runup(model, options);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;

  const auto signal = r.recording.column("disk.y");
  const Spectrogram s = compute_spectrogram(signal, r.recording.column("speed"), spec.runup.sample_rate,
                                            spec.spectrogram);
  GrowthOptions g;
  g.clearance = 1.0;  // a linear rotor has none and grows linearly: a ceiling of 0.1 m
  const WhirlGrowth growth = measure_growth(s, subsynchronous_peaks(s, OnsetOptions{}), g);
  int compared = 0;
  for (const GrowthSample& x : growth.samples) {
    EXPECT_NEAR(x.frequency_hz, std::sqrt(kStiffness / kMass) / kTwoPi, 2.0);
    if (x.amplitude < 100 * growth.seed_level) continue;  // the seed's share under 1 %
    const double linear = closed_form_real_part(x.speed_hz);
    EXPECT_NEAR(x.rate_per_s, linear, 0.02 * linear) << "at " << x.speed_hz << " Hz";
    ++compared;
  }
  EXPECT_GE(compared, 3);
  const double onset_hz = kDamping * std::sqrt(kStiffness / kMass) / kCross / kTwoPi;
  ASSERT_TRUE(growth.onset_speed_hz);
  // The target; measured 499.8 Hz (-0.7 %) with the growth band from 20x the seed.
  EXPECT_NEAR(*growth.onset_speed_hz, onset_hz, 0.01 * onset_hz);

  CampbellOptions c;
  c.speeds_hz = spec.campbell.speeds_hz;
  c.modal.modes = spec.campbell.modes;
  const CampbellResult campbell = run_campbell(make_linearizer(model, linearizer_options(spec.campbell)), c);
  RunupAnalysis analysis;
  analysis.spectrogram = s;
  analysis.growth = growth;
  const VerifyResult v = compare_onsets(campbell, r, &analysis, VerifyOptions{});
  ASSERT_TRUE(v.linear_speed_hz && v.growth_onset_speed_hz) << "linear or lag-free onset missing";
  EXPECT_NEAR(*v.linear_speed_hz, onset_hz, 1e-6 * onset_hz);
  EXPECT_GE(v.growth_rates.size(), 3u);
  EXPECT_NEAR(*v.growth_onset_speed_hz, onset_hz, 0.01 * onset_hz);
  EXPECT_EQ(v.status, VerifyStatus::kAgree);
}

}  // namespace
}  // namespace whirl
