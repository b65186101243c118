// Whirl limit cycles by shooting (transient/whirl_cycles.h) on the paper's Laval rotor
// (App. A.1) with short-bearing films and no unbalance, checked against what nobody in the
// shooting wrote: long constant-speed run-ups of the same DAE (the cycle they settle on),
// the linear analysis (where the branch starts) and a run-down (the hysteresis of a
// subcritical onset).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "model/model.h"
#include "stability/campbell.h"
#include "stability/operating_point.h"
#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

constexpr double kClearance = 9e-3 * 3.58e-3;  // the films' radial clearance, m

Model laval_model(const std::string& runup = "") {
  test::LavalCase c;
  c.name = "laval-short-autonomous";
  c.unbalance = false;
  c.runup = runup;
  return build_model(test::laval_case(c));
}

double largest_eps(const WhirlCycle& c) {
  double e = 0.0;
  for (const FilmEccentricity& f : c.max_eps) e = std::max(e, f.value);
  return e;
}

// The settled motion over a run-up's last `window` seconds: max eps of both films and the
// frequency of the disk's vertical motion (upward crossings of its mean).
struct Settled {
  double max_eps = 0.0, frequency_hz = 0.0;
};

Settled settled_tail(const RunupResult& r, double window) {
  const std::vector<double> t = r.recording.column(0), y = r.recording.column("disk.y");
  const std::vector<double> left = r.recording.column("left.eps"), right = r.recording.column("right.eps");
  const double start = t.back() - window;
  std::size_t first = 0;
  while (t[first] < start) ++first;
  Settled s;
  double mean = 0.0;
  for (std::size_t i = first; i < t.size(); ++i) {
    s.max_eps = std::max({s.max_eps, left[i], right[i]});
    mean += y[i] / (t.size() - first);
  }
  std::vector<double> crossings;
  for (std::size_t i = first; i + 1 < t.size(); ++i)
    if (y[i] < mean && y[i + 1] >= mean) crossings.push_back(t[i] + (mean - y[i]) / (y[i + 1] - y[i]) * (t[i + 1] - t[i]));
  if (crossings.size() >= 2) s.frequency_hz = (crossings.size() - 1) / (crossings.back() - crossings.front());
  return s;
}

std::string constant_runup(double speed_hz, double duration) {
  return fmt::format("profile = \"constant\"\nspeed_start = {}\nduration = {}\nsample_rate = 20000\n"
                     "record = [\"disk.y\", \"left.eps\", \"right.eps\"]\n",
                     speed_hz, duration);
}

// The branch's max eps at a speed, linearly between its orbits (a supercritical branch
// rises with the speed).
double branch_eps_at(const HopfPoint& h, double speed_hz) {
  for (std::size_t j = 1; j < h.branch.size(); ++j) {
    const WhirlCycle &a = h.branch[j - 1], &b = h.branch[j];
    if (speed_hz >= a.speed_hz && speed_hz <= b.speed_hz)
      return largest_eps(a) + (largest_eps(b) - largest_eps(a)) * (speed_hz - a.speed_hz) / (b.speed_hz - a.speed_hz);
  }
  ADD_FAILURE() << speed_hz << " Hz is outside the branch";
  return 0.0;
}

// A run-up settled over its last 0.3 s sits on the cycle within this (the branch is steep
// near the onset, 0.1 of eps per Hz, and its orbits relax slowly).
constexpr double kBranchEpsTolerance = 0.03;

// A constant-speed run-up from the equilibrium, the disk kicked by 1e-3 of the clearance.
RunupResult run_from_equilibrium(double speed_hz, double duration) {
  const Model model = laval_model(constant_runup(speed_hz, duration));
  ModelWorkspace ws = model.make_workspace();
  RunupOptions start = test::quiet();
  start.initial_state = equilibrium_state(model, speed_hz, ws);
  start.initial_state->q(model.rotor.nodes[1].first_dof) += 1e-3 * kClearance;
  return run_runup(model, start);
}

// Issue 18, check 2: at 300 Hz (above the linear onset) the cycle the shooting closes is the
// one a long constant-speed run-up from rest settles on.
TEST(CyclesLaval, CycleAt300HzMatchesTheSettledRunup) {
  const Model model = laval_model(constant_runup(300.0, 3.0));
  RotorCycleFlow flow(model, 300.0);
  const WhirlCycle c = find_cycle(flow, std::nullopt, true, CycleOptions{});
  ASSERT_EQ(c.status, CycleStatus::kConverged) << c.message;
  EXPECT_LT(c.floquet.trivial_distance, 1e-3);
  EXPECT_TRUE(c.stable);
  const RunupResult run = run_runup(model, test::quiet());
  ASSERT_EQ(run.status, RunupStatus::kCompleted) << run.message;
  const Settled s = settled_tail(run, 0.3);
  EXPECT_NEAR(largest_eps(c), s.max_eps, 0.005);
  EXPECT_NEAR(c.whirl_frequency_hz, s.frequency_hz, 0.01 * s.frequency_hz);
}

// Issue 18, checks 3 and 4: the Hopf branch starts at the linear onset; its type agrees with
// a run-up just above the onset and with a run-down through it.
TEST(CyclesLaval, HopfBranchStartsAtTheLinearOnsetAndItsTypeMatchesRunups) {
  const Model model = laval_model();
  CampbellOptions campbell;
  for (int k = 0; k <= 20; ++k) campbell.speeds_hz.push_back(200.0 + 5.0 * k);
  CycleOptions options;
  const CyclesResult r = analyse_cycles(model, campbell, options);
  ASSERT_FALSE(r.hopf.empty());
  const HopfPoint& h = r.hopf.front();
  ASSERT_TRUE(h.branch_speed_hz.has_value()) << h.message;
  EXPECT_NEAR(*h.branch_speed_hz, h.speed_hz, 0.01 * h.speed_hz);
  ASSERT_NE(h.type, "undetermined") << h.message;
  const double small_orbit = largest_eps(h.branch.front());
  // Just above the onset, from the equilibrium with a small kick: a subcritical onset jumps
  // to the large orbit beyond the fold; a supercritical one settles on the branch's orbit.
  const double speed_above = 1.02 * h.speed_hz;
  const RunupResult jump = run_from_equilibrium(speed_above, 2.0);
  ASSERT_EQ(jump.status, RunupStatus::kCompleted) << jump.message;
  const double eps_above = settled_tail(jump, 0.3).max_eps;
  if (h.type == "subcritical") {
    EXPECT_GT(eps_above, small_orbit + 0.2) << "no jump to a large orbit above a subcritical onset";
    ASSERT_TRUE(h.fold_speed_hz.has_value()) << h.message;
  } else {
    EXPECT_NEAR(eps_above, branch_eps_at(h, speed_above), kBranchEpsTolerance);
  }
  // A run-down through the onset from the whirl above it: below a subcritical onset the
  // whirl persists (down to about the fold); below a supercritical one it dies away (no
  // hysteresis). Above the onset a run-down lags the branch (0.70 against 0.56 at 1.02 of
  // the onset: the orbit relaxes at a Floquet rate near 0 there), so that is not compared.
  const double top = 1.03 * h.speed_hz, bottom = h.fold_speed_hz ? 0.9 * *h.fold_speed_hz : 0.95 * h.speed_hz;
  const Model down = laval_model(fmt::format(
      "profile = \"linear\"\nspeed_start = {}\nspeed_end = {}\nhold = 0\nramp_end = 4\nduration = 4\n"
      "sample_rate = 20000\nrecord = [\"disk.y\", \"left.eps\", \"right.eps\"]\n", top, bottom));
  RunupOptions o = test::quiet();
  o.settle_time = 1.0;
  const RunupResult rd = run_runup(down, o);
  ASSERT_EQ(rd.status, RunupStatus::kCompleted) << rd.message;
  const std::vector<double> t = rd.recording.column(0), left = rd.recording.column("left.eps");
  const auto time_at = [&](double speed) { return 4.0 * (top - speed) / (top - bottom); };
  // The largest eps over 0.05 s around the time the run-down passes `speed`.
  const auto eps_near = [&](double speed) {
    double e = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (std::abs(t[i] - time_at(speed)) < 0.025) e = std::max(e, left[i]);
    return e;
  };
  const double below = 0.98 * h.speed_hz;
  if (h.type == "subcritical") {
    EXPECT_GT(eps_near(below), small_orbit + 0.2) << "the whirl did not persist below the onset";
  } else {
    EXPECT_LT(eps_near(below), small_orbit + kBranchEpsTolerance) << "whirl below a supercritical onset";
  }
}

}  // namespace
}  // namespace whirl
