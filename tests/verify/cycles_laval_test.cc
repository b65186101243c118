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
  // Just above the onset, from the equilibrium: a subcritical onset jumps to the large orbit
  // beyond the fold; a supercritical one settles on a small orbit near the branch's start.
  const Model above = laval_model(constant_runup(1.02 * h.speed_hz, 2.0));
  ModelWorkspace ws = above.make_workspace();
  RunupOptions start = test::quiet();
  start.initial_state = equilibrium_state(above, 1.02 * h.speed_hz, ws);
  start.initial_state->q(above.rotor.nodes[1].first_dof) += 1e-3 * kClearance;  // the disk's y: a small kick
  const RunupResult jump = run_runup(above, start);
  ASSERT_EQ(jump.status, RunupStatus::kCompleted) << jump.message;
  const double eps_above = settled_tail(jump, 0.3).max_eps;
  if (h.type == "subcritical") {
    EXPECT_GT(eps_above, small_orbit + 0.2) << "no jump to a large orbit above a subcritical onset";
    ASSERT_TRUE(h.fold_speed_hz.has_value()) << h.message;
    // Run-down from the whirl above the onset to below the fold: the whirl persists below
    // the onset and collapses near the fold.
    const double top = 1.05 * h.speed_hz, bottom = 0.9 * *h.fold_speed_hz;
    const Model down = laval_model(fmt::format(
        "profile = \"linear\"\nspeed_start = {}\nspeed_end = {}\nhold = 0\nramp_end = 4\nduration = 4\n"
        "sample_rate = 20000\nrecord = [\"disk.y\", \"left.eps\", \"right.eps\"]\n", top, bottom));
    RunupOptions o = test::quiet();
    o.settle_time = 1.0;
    const RunupResult rd = run_runup(down, o);
    ASSERT_EQ(rd.status, RunupStatus::kCompleted) << rd.message;
    const std::vector<double> t = rd.recording.column(0), left = rd.recording.column("left.eps");
    // The eccentricity at the linear onset speed (passed at t_onset) is still the whirl's.
    const double t_onset = 4.0 * (top - h.speed_hz) / (top - bottom);
    const auto at = [&](double time) { return left[std::min<std::size_t>(t.size() - 1, time * 20000)]; };
    EXPECT_GT(at(t_onset + 0.2), small_orbit + 0.2) << "the whirl did not persist below the onset";
  } else {
    EXPECT_LT(eps_above, largest_eps(h.branch.back()) + 0.05);
  }
}

}  // namespace
}  // namespace whirl
