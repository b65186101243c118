// Unit tests of compare_onsets (transient/verify_onsets.h): agreement within the tolerance,
// disagreement beyond it, no onset on either side, one onset missing, and the order of the
// statuses (run-up interrupted or failed before a failed Campbell sweep).
#include "transient/verify_onsets.h"

#include <gtest/gtest.h>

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
  c.onset = onset;
  c.crossings = {onset};
  return c;
}

RunupAnalysis analysis_with_onset(double speed_hz, double frequency_hz) {
  RunupAnalysis a;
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
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kAgree);
  EXPECT_TRUE(v.agree);
  EXPECT_DOUBLE_EQ(v.relative_difference, 0.1);
  EXPECT_EQ(*v.linear_speed_hz, 200.0);
  EXPECT_EQ(*v.linear_frequency_hz, 95.0);
  EXPECT_EQ(*v.runup_speed_hz, 220.0);
  EXPECT_EQ(*v.runup_frequency_hz, 100.0);
  EXPECT_TRUE(v.message.empty());
}

TEST(VerifyOnsets, OnsetsBeyondTheToleranceDisagree) {
  const RunupAnalysis a = analysis_with_onset(220.0, 100.0);
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, &a, tolerance(0.05));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_FALSE(v.agree);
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
  const VerifyResult v = compare_onsets(sweep_with_onset(200.0, 95.0), RunupResult{}, nullptr, tolerance(0.15));
  EXPECT_EQ(v.status, VerifyStatus::kDisagree);
  EXPECT_TRUE(std::isnan(v.relative_difference));
}

TEST(VerifyOnsets, RunupStatusComesBeforeTheCampbellSweepsAndKeepsTheComparison) {
  const RunupAnalysis a = analysis_with_onset(210.0, 100.0);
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
