// Validation of the run-up integrator's ring-speed equation (transient/runup.h) on a
// centred full-floating ring bearing (no load, no unbalance: shaft and ring stay centred).
// With concentric films the friction torques are Petroff's, T = 2 pi eta R^3 L dOmega / c
// (Hamrock, Schmid & Jacobson, Fundamentals of Machine Elements / Fluid Film Lubrication,
// Petroff's equation), so J_R w' = 2 pi eta (a (Omega - w) - b w), a = R_i^3 L_i / c_i,
// b = R_o^3 L_o / c_o:
//   J_R = 0 (algebraic ring speed): w = Omega a / (a + b) at all times;
//   J_R > 0 from rest: w(t) = Omega a / (a + b) (1 - exp(-t / tau)), tau = J_R / (2 pi eta (a + b)).
// Dimensions of the paper's turbocharger rings (App. A.2), short-bearing films.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "io/case_reader.h"
#include "support/floating_ring_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

constexpr double kEta = 7e-3;
constexpr double kA = 3.75e-3 * 3.75e-3 * 3.75e-3 * 5e-3 / 12.5e-6;
constexpr double kB = 6.5e-3 * 6.5e-3 * 6.5e-3 * 8e-3 / 35e-6;
constexpr double kRatio = kA / (kA + kB);

TEST(FloatingRing, MasslessRingSpeedIsThePetroffTorqueBalance) {
  const Model model = build_model(read_case_string(test::kFloatingRingCase, "ring.toml"));
  RunupOptions o = test::quiet();
  o.settle_time = 0.0;  // from rest: IDACalcIC must find the algebraic ring speed at once
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const auto ring = r.recording.column("frb.ring.speed");
  // 1e-6 relative: the balance is linear in w (IDA's Newton solves it to rounding) and
  // the residual tolerance rtol = 1e-8 applies to the differential components only.
  for (double w : ring) EXPECT_NEAR(w, kRatio * 1000.0, 1e-6 * kRatio * 1000.0);
  for (double e : r.recording.column("frb.inner.eps")) EXPECT_LT(e, 1e-9);
}

TEST(FloatingRing, RingSpinsUpWithThePetroffTimeConstant) {
  const double tau = 0.02;  // s
  const double inertia = tau * 2.0 * std::numbers::pi * kEta * (kA + kB);
  const Model model = build_model(read_case_string(
      test::kFloatingRingCase, "ring.toml", {fmt::format("bearings.0.ring_polar_inertia={}", inertia)}));
  RunupOptions o = test::quiet();
  o.settle_time = 0.0;
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const auto t = r.recording.column("time"), ring = r.recording.column("frb.ring.speed");
  const double w_end = kRatio * 1000.0;
  // 1e-5 of the final speed: BDF's global error at rtol = 1e-8 on this linear first-order
  // decay over 5 time constants is ~1e-7 relative.
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(ring[i], w_end * (1.0 - std::exp(-t[i] / tau)), 1e-5 * w_end) << "t = " << t[i];
}

}  // namespace
}  // namespace whirl
