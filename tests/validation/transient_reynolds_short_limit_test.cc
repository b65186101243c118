// A run-up with finite-length Reynolds films converges to the same run-up with short-bearing
// (Ocvirk) films as L/D -> 0 (issue #4; the static limit is in film_reynolds_limits_test).
//
// The short-bearing pressure is p = -3 eta (L^2/4 - x^2) (dh/dt-source)/h^3, so its forces
// scale with eta L^3: holding eta L^3 fixed while L shrinks keeps the short-bearing run-up
// identical at every L, and the Reynolds run-up must approach it. Reference: Ocvirk's
// short-bearing solution (Ocvirk 1952; Childs, Turbomachinery Rotordynamics, 1993, Sec. 3.4),
// whose neglected circumferential pressure flow is O((L/D)^2) relative to the axial one.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "model/model.h"
#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

constexpr double kRadius = 9e-3;     // m, paper App. A.1
constexpr double kClearance = 3.58e-3 * kRadius;
constexpr double kEtaL3 = 6.4e-3 * 1e-6;  // Pa s m^3: the paper's eta L^3 (6.4 mPa s, 10 mm)

// The left journal's path, m.
struct JournalPath {
  std::vector<double> y, z;
};

// The Laval rotor (massless journals, unbalance) dropped from the concentric rest position
// at a constant 150 Hz (below the whirl onset): 40 ms of the transient into the unbalance
// orbit, with films of length `length`.
JournalPath drop_transient(const std::string& model, double length) {
  std::vector<std::string> set;
  const double viscosity = kEtaL3 / (length * length * length);
  for (const char* b : {"bearings.0.film.", "bearings.1.film."}) {
    const std::string p(b);
    set.push_back(p + "model=\"" + model + "\"");
    set.push_back(p + "cavitation=\"gumbel\"");
    set.push_back(fmt::format("{}length={:.17g}", p, length));
    set.push_back(fmt::format("{}viscosity={:.17g}", p, viscosity));
    set.push_back(p + "grid=[48, 12]");
  }
  const Model m = build_model(test::laval_case({.name = "laval-" + model,
                                                .runup = R"(profile = "constant"
speed_start = 150
duration = 0.04
sample_rate = 5000
)"},
                                               set));
  RunupOptions o = test::quiet();
  o.settle_time = 0.0;
  const RunupResult r = run_runup(m, o);
  EXPECT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  return {r.recording.column("journal_left.y"), r.recording.column("journal_left.z")};
}

// Largest distance between the two runs' left-journal positions, relative to the clearance.
double max_distance(const JournalPath& a, const JournalPath& b) {
  EXPECT_EQ(a.y.size(), b.y.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.y.size() && i < b.y.size(); ++i)
    d = std::max(d, std::hypot(a.y[i] - b.y[i], a.z[i] - b.z[i]));
  return d / kClearance;
}

TEST(ReynoldsShortLimit, RunupConvergesToTheShortBearingRunup) {
  const double d = 2.0 * kRadius;
  const JournalPath short_film = drop_transient("short", d / 4.0);
  // The short-bearing run-up does not depend on L at fixed eta L^3 (to the integrator's
  // tolerance): the premise of the comparison.
  EXPECT_LT(max_distance(short_film, drop_transient("short", d / 8.0)), 1e-4);
  // The journal moves: a comparison of two resting journals would prove nothing.
  EXPECT_GT(std::abs(short_film.y.back() - short_film.y.front()), 0.1 * kClearance);

  const double e4 = max_distance(drop_transient("reynolds", d / 4.0), short_film);
  const double e8 = max_distance(drop_transient("reynolds", d / 8.0), short_film);
  // O((L/D)^2) would give a ratio of 4; the static forces fall 3.5x per halving of L/D at
  // this grid (film_reynolds_limits_test), the trajectories with them (measured: 1.2 % and
  // 0.44 % of the clearance, ratio 2.9; at L/D = 1/16 0.23 %, where the 48 x 12 grid's own
  // error starts to dominate, so the test stops at 1/8).
  EXPECT_GT(e4 / e8, 2.5) << "e(L/D=1/4) = " << e4 << ", e(L/D=1/8) = " << e8;
  std::printf("e(L/D=1/4) = %.4g, e(L/D=1/8) = %.4g (fraction of the clearance)\n", e4, e8);
  EXPECT_LT(e8, 0.02) << "e(L/D=1/8) = " << e8;
}

}  // namespace
}  // namespace whirl
