// Unit tests of compare_onsets (transient/verify_onsets.h): the lag-free (growth) onset
// agreeing within the tolerance, disagreeing beyond it, no onset on either side, one onset
// missing, no whirl in a run too short to show one, a whirl without growth windows and a
// run-down (inconclusive), the messages, the growth rates against
// Re lambda interpolated on the sweep, the lag-free onset carried down a curved damping map
// from rates far above it, the verify run-up's perturbation, and the order of the statuses
// (run-up interrupted or failed before a failed Campbell sweep).
#include "transient/verify_onsets.h"

#include "model/model.h"
#include "support/laval_case.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace whirl {
namespace {

CampbellResult sweep_with_onset(double speed_hz, double frequency_hz) {
  CampbellResult c;
  c.speeds_hz = {100.0, 200.0, 300.0};
  c.status.resize(3);
  Crossing onset;
  onset.speed_hz = speed_hz;
  onset.frequency_hz = frequency_hz;
  onset.mode_id = 0;
  c.onset = onset;
  c.crossings = {onset};
  // Mode 0: Re lambda = 0.5 (speed - onset) 1/s per Hz at the three speeds.
  TrackedMode m;
  m.id = 0;
  for (double s : c.speeds_hz) {
    m.real_part.push_back(0.5 * (s - speed_hz));
    m.damping_ratio.push_back(-0.01 * (s - speed_hz));
  }
  c.modes = {m};
  return c;
}

// A threshold onset at speed_hz and a growth onset 10 Hz below it.
RunupAnalysis analysis_with_onset(double speed_hz, double frequency_hz) {
  RunupAnalysis a;
  a.growth.onset_speed_hz = speed_hz - 10.0;
  WhirlEvent before;  // not an onset: ignored
  before.kind = WhirlEventKind::kFrequencyChange;
  before.speed_hz = 10.0;
  WhirlEvent onset;
  onset.speed_hz = speed_hz;
  onset.frequency_hz = frequency_hz;
  a.events = {before, onset};
  return a;
}

VerifyOptions tolerance(double t) {
  VerifyOptions o;
  o.tolerance = t;
  return o;
}

TEST(VerifyOnsets, OnsetsWithinTheToleranceAgree) {
  const RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.06));
  EXPECT_EQ(v.status, VerifyStatus::kAgree);
  EXPECT_TRUE(v.agree);
  EXPECT_DOUBLE_EQ(v.relative_difference, 0.05);  // the growth onset, 210 Hz
  EXPECT_DOUBLE_EQ(v.threshold_relative_difference, 0.1);
  EXPECT_EQ(*v.growth_onset_speed_hz, 210.0);  // no rates in the sweep: the line's zero
  EXPECT_EQ(*v.growth_line_onset_speed_hz, 210.0);
  EXPECT_EQ(*v.linear_speed_hz, 200.0);
  EXPECT_EQ(*v.linear_frequency_hz, 95.0);
  EXPECT_EQ(*v.runup_speed_hz, 220.0);
  EXPECT_EQ(*v.runup_frequency_hz, 100.0);
  EXPECT_TRUE(v.message.empty());
}

TEST(VerifyOnsets, OnsetsBeyondTheToleranceDisagree) {
  const RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.04));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_FALSE(v.agree);
  EXPECT_FALSE(v.onsets_agree);
  EXPECT_NE(v.message.find("lag-free onset 210.0 Hz differs from the linear 200.0 Hz by 5.0 %, more than the "
                           "tolerance 4.0 %"),
            std::string::npos)
      << v.message;
}

TEST(VerifyOnsets, GrowthRatesAreComparedWithReLambdaAtTheSameSpeeds) {
  RunupAnalysis a = analysis_with_onset(210.0, 100.0);
  a.growth.onset_speed_hz = 200.0;
  // Re lambda at 250 Hz: between the sweep's 200 (onset, 0) and 300 Hz (50): 25 1/s.
  a.growth.samples = {{0.0, 250.0, 120.0, 1e-6, 25.0 * 1.1}, {0.0, 350.0, 120.0, 1e-6, 1.0}};
  VerifyOptions o = tolerance(0.05);
  o.growth_tolerance = 0.15;
  VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, o);
  ASSERT_EQ(v.growth_rates.size(), 1u);  // 350 Hz lies outside the sweep
  EXPECT_DOUBLE_EQ(v.growth_rates[0].linear_per_s, 25.0);
  EXPECT_DOUBLE_EQ(v.growth_rates[0].measured_per_s, 27.5);
  EXPECT_NEAR(v.growth_difference, 0.1, 1e-12);
  // The lag-free onset: the map shifted by the rates' offset, 0.5 (speed - 200) + 2.5 = 0.
  EXPECT_NEAR(v.growth_offset, 2.5, 1e-12);
  ASSERT_TRUE(v.growth_onset_speed_hz);
  EXPECT_NEAR(*v.growth_onset_speed_hz, 195.0, 1e-9);
  EXPECT_EQ(*v.growth_line_onset_speed_hz, 200.0);
  EXPECT_TRUE(v.agree);
  o.growth_tolerance = 0.05;
  v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, o);
  EXPECT_TRUE(v.onsets_agree);
  EXPECT_FALSE(v.growth_agree);
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
}

// A curved damping map, Re lambda = 0.5 x - 0.004 x^2 with x = speed - 200 Hz, on a 5 Hz grid,
// and rates 0.5 1/s above it from 240 to 260 Hz, where the map's slope has fallen to a fifth:
// a straight line through the rates (15.5 1/s at 250 Hz, slope 0.1) crosses zero near 95 Hz,
// the shifted map at the zero of 0.5 x - 0.004 x^2 + 0.5, x = -0.9925 (the grid's chords
// move it by about 0.03 Hz).
TEST(VerifyOnsets, LagFreeOnsetFollowsTheDampingMapFromRatesFarAboveIt) {
  const auto map = [](double speed) { return 0.5 * (speed - 200.0) - 0.004 * (speed - 200.0) * (speed - 200.0); };
  CampbellResult c = sweep_with_onset(200.0, 95.0);
  c.speeds_hz.clear();
  c.modes[0].real_part.clear();
  c.modes[0].damping_ratio.clear();
  for (double speed = 150.0; speed <= 300.0; speed += 5.0) {
    c.speeds_hz.push_back(speed);
    c.modes[0].real_part.push_back(map(speed));
    c.modes[0].damping_ratio.push_back(-0.01 * map(speed));
  }
  c.status.resize(c.speeds_hz.size());
  RunupAnalysis a = analysis_with_onset(270.0, 100.0);
  a.growth.onset_speed_hz = 95.0;  // the line's zero
  for (double speed = 240.0; speed <= 260.0; speed += 2.0) a.growth.samples.push_back({0.0, speed, 100.0, 1e-6, map(speed) + 0.5});
  const VerifyResult v = compare_onsets(c, RunupResult{}, &a, tolerance(0.05));
  EXPECT_NEAR(v.growth_offset, 0.5, 0.02);  // the map's chords at the rates: under 0.025 1/s
  ASSERT_TRUE(v.growth_onset_speed_hz);
  const double x = (0.5 - std::sqrt(0.25 + 4 * 0.004 * 0.5)) / (2 * 0.004);
  EXPECT_NEAR(*v.growth_onset_speed_hz, 200.0 + x, 0.1);
  EXPECT_EQ(*v.growth_line_onset_speed_hz, 95.0);
  EXPECT_EQ(v.status, VerifyStatus::kAgree);
}

TEST(VerifyOnsets, VerifyRunupsAreSeededUnlessTheCaseSaysNo) {
  const Model model = build_model(test::laval_case({}));
  RunupSpec r;
  EXPECT_TRUE(verify_runup_spec(model, r).perturbation.enabled);
  r.perturbation.given = true;  // [runup.perturbation] enabled = false
  r.perturbation.enabled = false;
  EXPECT_FALSE(verify_runup_spec(model, r).perturbation.enabled);
  EXPECT_EQ(verify_runup_spec(model, r).atol, r.atol);  // unseeded: the case's numerics
}

// The Laval rotor: 2.5 kg at the disk, the massless journals perturbed; film clearance
// 9 mm x 3.58e-3 = 32.2 um.
TEST(VerifyOnsets, VerifyRunupsSeedPerStaticLoadAndResolveTheSeed) {
  const Model model = build_model(test::laval_case({}));
  const RunupSpec r = verify_runup_spec(model, RunupSpec{});
  EXPECT_NEAR(r.perturbation.level, 3e-6 * 2.5 * 9.81 / 2.0, 1e-12);
  EXPECT_TRUE(r.perturbation.level_given);
  EXPECT_NEAR(r.atol, 1e-7 * 9e-3 * 3.58e-3, 1e-18);
  RunupSpec stated;
  stated.perturbation.level = 0.5;
  stated.perturbation.level_given = true;
  stated.atol = 1e-13;
  EXPECT_EQ(verify_runup_spec(model, stated).perturbation.level, 0.5);
  EXPECT_EQ(verify_runup_spec(model, stated).atol, 1e-13);  // a tighter one is kept
}

TEST(VerifyOnsets, NoOnsetOnEitherSideAgrees) {
  CampbellResult c = sweep_with_onset(200.0, 95.0);
  c.onset.reset();
  const VerifyResult v = compare_onsets(c, RunupResult{}, nullptr, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kAgree);
  EXPECT_TRUE(std::isnan(v.relative_difference));
  EXPECT_FALSE(v.linear_speed_hz);
  EXPECT_FALSE(v.runup_speed_hz);
}

TEST(VerifyOnsets, AnOnsetOnOneSideOnlyDisagrees) {
  const RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  CampbellResult stable = sweep_with_onset(200.0, 95.0);
  stable.onset.reset();
  stable.crossings.clear();
  for (double& r : stable.modes[0].real_part) r = -std::abs(r) - 1.0;
  const VerifyResult v = compare_onsets(stable, RunupResult{}, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_TRUE(std::isnan(v.relative_difference));
  EXPECT_NE(v.message.find("lag-free onset is 210.0 Hz; the linear analysis finds no onset"), std::string::npos)
      << v.message;
}

// A threshold onset alone does not give the lag-free onset: nothing to compare.
TEST(VerifyOnsets, AWhirlWithoutGrowthWindowsIsInconclusive) {
  RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  a.growth.onset_speed_hz.reset();
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kInconclusive);
  EXPECT_NE(v.message.find("threshold onset 220.0 Hz"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("slower ramp"), std::string::npos) << v.message;
}

// A run-up without any whirl: windows every 0.1 s at 100 + 10 t Hz up to end_hz.
RunupAnalysis quiet_run_to(double end_hz) {
  RunupAnalysis a;
  for (int i = 0; 100.0 + i <= end_hz + 1e-9; ++i) {
    a.spectrogram.times.push_back(0.1 * i);
    a.spectrogram.speeds_hz.push_back(100.0 + i);
  }
  return a;
}

// Re lambda = 0.5 (speed - 200) 1/s per Hz on 10 Hz/s: the whirl grows (speed - 200)^2 / 40
// e-folds up to a speed; 5 e-folds, what an onset needs, at 214.1 Hz.
TEST(VerifyOnsets, NoWhirlInARunThatEndsNearTheOnsetIsInconclusive) {
  const RunupAnalysis a = quiet_run_to(210.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.05));
  EXPECT_EQ(v.status, VerifyStatus::kInconclusive);
  EXPECT_NEAR(v.linear_growth_efolds, 100.0 / 40.0, 1e-9);
  EXPECT_NE(v.message.find("runup.speed_end"), std::string::npos) << v.message;
  EXPECT_FALSE(v.agree);
}

TEST(VerifyOnsets, NoWhirlInARunWellPastTheOnsetDisagrees) {
  const RunupAnalysis a = quiet_run_to(230.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.05));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_NEAR(v.linear_growth_efolds, 900.0 / 40.0, 1e-9);
  EXPECT_NE(v.message.find("the run-up shows no whirl"), std::string::npos) << v.message;
}

TEST(VerifyOnsets, ARunDownIsInconclusive) {
  RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  a.spectrogram = quiet_run_to(230.0).spectrogram;
  std::reverse(a.spectrogram.speeds_hz.begin(), a.spectrogram.speeds_hz.end());
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.01));
  EXPECT_EQ(v.status, VerifyStatus::kInconclusive);
  EXPECT_NE(v.message.find("falls from 230.0 to 100.0 Hz"), std::string::npos) << v.message;
  // Even where its onsets happen to agree.
  const VerifyResult wide = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.2));
  EXPECT_TRUE(wide.agree);
  EXPECT_EQ(wide.status, VerifyStatus::kInconclusive);
}

// A quiet run past the sweep's last speed (300 Hz): the expected growth is unknown, and the
// message says so instead of printing it.
TEST(VerifyOnsets, NoWhirlInARunPastTheSweepNamesTheSweep) {
  const RunupAnalysis a = quiet_run_to(310.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.05));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_EQ(v.message.find("nan"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("extend [campbell].speeds"), std::string::npos) << v.message;
}

TEST(VerifyOnsets, RunupStatusComesBeforeTheCampbellSweepsAndKeepsTheComparison) {
  const RunupAnalysis a = analysis_with_onset(215.0, 100.0);
  CampbellResult failed = sweep_with_onset(200.0, 95.0);
  failed.status[1] = {false, "speed 200 Hz: film closed"};
  RunupResult interrupted;
  interrupted.status = RunupStatus::kInterrupted;
  interrupted.message = "interrupted at t = 1 s";
  VerifyResult v = compare_onsets(failed, interrupted, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kRunupInterrupted);
  EXPECT_EQ(v.message, "interrupted at t = 1 s");
  EXPECT_TRUE(v.agree);

  RunupResult closed;
  closed.status = RunupStatus::kFilmClosed;
  closed.message = "film closed";
  EXPECT_EQ(compare_onsets(failed, closed, &a, tolerance(0.15)).status, VerifyStatus::kRunupFailed);

  v = compare_onsets(failed, RunupResult{}, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kCampbellFailed);
  EXPECT_EQ(v.message, "speed 200 Hz: film closed");
}

TEST(VerifyOnsets, AnUnrefinedCrossingFailsTheSweep) {
  CampbellResult c = sweep_with_onset(200.0, 95.0);
  c.crossings[0].refined = false;
  c.crossings[0].message = "bisection stopped at 199 Hz";
  const RunupAnalysis a = analysis_with_onset(200.0, 95.0);
  const VerifyResult v = compare_onsets(c, RunupResult{}, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kCampbellFailed);
  EXPECT_EQ(v.message, "bisection stopped at 199 Hz");
}

}  // namespace
}  // namespace whirl
