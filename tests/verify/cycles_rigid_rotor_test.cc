// The Hopf type of a rigid rotor in short pi-film bearings on both sides of its boundary in
// static eccentricity, the fold of the subcritical side and its run-down hysteresis
// (transient/whirl_cycles.h), checked against what the shooting did not compute: Lund's
// closed-form onset (tests/support/short_bearing_stability.h), the first Lyapunov
// coefficient of the closed-form forces (tests/support/short_bearing_lyapunov.h), the
// literature's sides as we recall them (subcritical at small eps0, supercritical at large;
// not checked against the papers), the Floquet multipliers (stability changes at
// the fold) and a run-down of the same DAE (the whirl persists below the onset down to
// about the fold).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "io/case_reader.h"
#include "model/model.h"
#include "support/runup_options.h"
#include "support/short_bearing_lyapunov.h"
#include "support/short_bearing_stability.h"
#include "transient/runup.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

const std::string kLightCase = std::string(WHIRL_SOURCE_DIR) + "/cases/rigid_rotor_light_load.toml";

// The shipped light-load case with the journal's mass (the load per bearing) replaced.
Model rigid_rotor(double mass_kg) {
  return autonomous_model(read_case(kLightCase, {fmt::format("rotor.nodes.0.mass=\"{} kg\"", mass_kg)}));
}

// Lund's onset of the closed form for that journal under its weight, Hz.
double lund_onset_hz(double mass_kg) {
  const double w = test::rigid_rotor_threshold(test::ShortBearingGeometry{}, mass_kg, mass_kg * test::kGravity,
                                               2 * std::numbers::pi * 100, 2 * std::numbers::pi * 400);
  return w / (2 * std::numbers::pi);
}

double largest_eps(const WhirlCycle& c) {
  double e = 0.0;
  for (const FilmEccentricity& f : c.max_eps) e = std::max(e, f.value);
  return e;
}

// The cycles at speeds around the onset (the Campbell sweep brackets it) and its Hopf point.
CyclesResult cycles_near_onset(double mass_kg, const std::vector<double>& speeds_hz) {
  CampbellOptions campbell;
  campbell.speeds_hz = speeds_hz;
  campbell.modal.modes = 2;
  return analyse_cycles(rigid_rotor(mass_kg), campbell, CycleOptions{});
}

// Static eccentricity ratios at the onset: 0.063 at 0.5 kg, 0.233 at 2 kg, 0.567 at 10 kg
// (the shipped rigid_rotor_short_bearing.toml); whirl's boundary is at 0.14
// (docs/numerics.md, "Hopf type of the rigid rotor").
TEST(CyclesRigidRotor, HopfTypeOnBothSidesOfTheEccentricityBoundary) {
  for (const double mass : {2.0, 10.0}) {
    const double onset = lund_onset_hz(mass);
    const CyclesResult r = cycles_near_onset(mass, {0.97 * onset, 1.03 * onset});
    ASSERT_EQ(r.hopf.size(), 1u) << mass << " kg";
    EXPECT_NEAR(r.hopf[0].speed_hz, onset, 1e-4 * onset) << mass << " kg";
    EXPECT_EQ(r.hopf[0].type, "supercritical") << mass << " kg: " << r.hopf[0].message;
    EXPECT_FALSE(r.hopf[0].fold_speed_hz.has_value());
  }
}

// The boundary of the two types in eps0: where the first Lyapunov coefficient of the
// closed-form short-bearing journal changes sign (eps0 = 0.141, mass 1.140 kg). whirl's type
// from the branch direction must agree 5 % of the journal mass (about 5 % of eps0) to
// either side of it.
TEST(CyclesRigidRotor, TypeBoundaryIsWhereTheFirstLyapunovCoefficientChangesSign) {
  const auto l1_at = [](double mass) {
    test::ShortBearingJournal j;
    j.mass = mass;
    j.omega = 2 * std::numbers::pi * lund_onset_hz(mass);
    return test::first_lyapunov_coefficient(j);
  };
  EXPECT_GT(l1_at(0.5), 0.0);   // subcritical at eps0 0.063
  EXPECT_LT(l1_at(10.0), 0.0);  // supercritical at eps0 0.567
  const double boundary = test::bisect(l1_at, 0.5, 10.0);
  const double eps_boundary = test::static_eccentricity(test::ShortBearingGeometry{}, 2 * std::numbers::pi * lund_onset_hz(boundary),
                                                        boundary * test::kGravity);
  EXPECT_NEAR(eps_boundary, 0.14, 0.01) << "the closed form moved (docs/numerics.md)";
  for (const double factor : {0.95, 1.05}) {
    const double mass = factor * boundary, onset = lund_onset_hz(mass);
    const CyclesResult r = cycles_near_onset(mass, {0.99 * onset, 1.01 * onset});
    ASSERT_EQ(r.hopf.size(), 1u) << mass << " kg";
    EXPECT_EQ(r.hopf[0].type, factor < 1 ? "subcritical" : "supercritical")
        << mass << " kg, l1 = " << l1_at(mass) << ": " << r.hopf[0].message;
  }
}

// The subcritical side: the small cycles are unstable and bend back to a fold below the
// onset, where they turn stable (a multiplier crosses 1 there, found by the Floquet analysis,
// not by the speeds); between fold and onset the large whirl is stable beside the stable
// equilibrium.
TEST(CyclesRigidRotor, SubcriticalOnsetHasAFoldWhereTheBranchTurnsStable) {
  const double onset = lund_onset_hz(0.5);
  // 1 Hz steps: the continuation down from the whirl above the onset fails at 4-5 Hz steps,
  // and up to 1 Hz above the onset the settle from rest has not grown a whirl (docs/numerics.md,
  // "Periodic orbits by shooting").
  std::vector<double> speeds;
  for (int k = -4; k <= 3; ++k) speeds.push_back(onset + k);
  const CyclesResult r = cycles_near_onset(0.5, speeds);
  ASSERT_EQ(r.hopf.size(), 1u);
  const HopfPoint& h = r.hopf[0];
  EXPECT_NEAR(h.speed_hz, onset, 1e-4 * onset);
  ASSERT_EQ(h.type, "subcritical") << h.message;
  ASSERT_TRUE(h.fold_speed_hz.has_value()) << h.message;
  EXPECT_LT(*h.fold_speed_hz, 0.97 * onset);
  // The branch's slowest orbit is the fold's neighbour; stability flips within one orbit of it.
  const auto slowest = std::min_element(h.branch.begin(), h.branch.end(),
                                        [](const WhirlCycle& a, const WhirlCycle& b) { return a.speed_hz < b.speed_hz; });
  EXPECT_NEAR(slowest->speed_hz, *h.fold_speed_hz, 0.002 * onset);
  const std::size_t turn = slowest - h.branch.begin();
  for (std::size_t j = 0; j + 1 < turn; ++j) EXPECT_FALSE(h.branch[j].stable) << "small orbit " << j << " stable";
  for (std::size_t j = turn + 1; j < h.branch.size(); ++j) EXPECT_TRUE(h.branch[j].stable) << "large orbit " << j << " unstable";
  for (std::size_t k = 0; k < 4; ++k) {  // below the onset
    const WhirlCycle& c = r.cycles[k];
    ASSERT_EQ(c.status, CycleStatus::kConverged) << c.speed_hz << " Hz: " << c.message;
    EXPECT_TRUE(c.stable);
    EXPECT_GT(largest_eps(c), 0.6);
    EXPECT_TRUE(r.campbell.modal[k].stable());
  }
}

// The shipped case's run-down (200 Hz held, then 10 Hz/s down, here to 170 Hz): the whirl
// grown at 200 Hz persists below the onset down to about the fold and is gone below it.
TEST(CyclesRigidRotor, RunDownWhirlsBelowTheOnsetDownToAboutTheFold) {
  const double onset = lund_onset_hz(0.5);
  const CyclesResult r = cycles_near_onset(0.5, {0.99 * onset, 1.01 * onset});
  ASSERT_TRUE(r.hopf.size() == 1 && r.hopf[0].fold_speed_hz.has_value());
  const double fold = *r.hopf[0].fold_speed_hz;
  const Model model = autonomous_model(read_case(kLightCase, {"runup.speed_end=170", "runup.ramp_end=4.5", "runup.duration=4.5"}));
  const RunupResult run = run_runup(model, test::quiet());
  ASSERT_EQ(run.status, RunupStatus::kCompleted) << run.message;
  const std::vector<double> t = run.recording.column(0), speed = run.recording.column("speed"),
                            eps = run.recording.column("bearing.eps");
  double lowest_whirl = onset, after_fold = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 1.5) continue;  // the hold at 200 Hz, the whirl growing
    if (speed[i] > 1.01 * fold && speed[i] < onset) {
      EXPECT_GT(eps[i], 0.5) << "no whirl at " << speed[i] << " Hz";
    }
    if (eps[i] > 0.5) lowest_whirl = std::min(lowest_whirl, speed[i]);
    if (speed[i] < 0.95 * fold) after_fold = std::max(after_fold, eps[i]);
  }
  // The ramp lags the fold (the whirl decays slowly near it): within 3 % of it.
  EXPECT_NEAR(lowest_whirl, fold, 0.03 * fold);
  EXPECT_LT(after_fold, 0.2) << "whirl below the fold";
}

}  // namespace
}  // namespace whirl
