// Validation: stability threshold of a rigid symmetric rotor in two short (Ocvirk, pi-film)
// journal bearings, through the whole chain equilibrium -> FD linearization -> run_campbell,
// against Lund's criterion evaluated with the closed-form short-bearing coefficients.
//
// By symmetry the cylindrical mode of the rigid rotor (mass 2m) is that of a mass m in one
// bearing carrying the static load f = m g, which is what is modelled (one lumped node).
// Closed-form coefficients and Lund's kappa, gamma^2: short_bearing_stability.h (Friswell et
// al. 2010, Sec. 5.5-5.6). For the rigid rotor the film's dynamic load is the inertia of the
// journal, k_eq = m nu^2 = m gamma^2 Omega^2, so the threshold is m c Omega^2 / f = kappa / gamma^2
// and the rotor is stable while Mbar = m c Omega^2 / f < kappa / gamma^2; for gamma^2 < 0
// (eps > ~0.756) it is stable at any mass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stability/campbell.h"
#include "stability/operating_point.h"
#include "support/short_bearing_stability.h"
#include "support/journal_case.h"

namespace whirl {
namespace {

using test::bisect;
using test::kGravity;
using test::kRotorMass;
using test::lund_threshold;

constexpr double kPi = std::numbers::pi;
const test::ShortBearingGeometry kGeometry;

double eccentricity(double omega, double load) { return test::static_eccentricity(kGeometry, omega, load); }

CaseSpec short_bearing_rotor(double mass, double gravity) {
  return test::journal_in_bearing(mass, test::short_bearing(kGeometry, 0), gravity);
}

TEST(LundShortBearing, ClosedFormCriterionChangesSignNear0756) {
  // Self-check of the transcribed coefficients against the published limit (Friswell Sec. 5.6:
  // the short-bearing rigid rotor is stable at every speed above eps ~ 0.756).
  const double e0 = bisect([](double e) { return lund_threshold(e).gamma2; }, 0.5, 0.9);
  EXPECT_NEAR(e0, 0.756, 0.0005);
}

TEST(LundShortBearing, OnsetSpeedMatchesLundCriterion) {
  const double load = kRotorMass * kGravity;
  const double omega_c =
      test::rigid_rotor_threshold(kGeometry, kRotorMass, load, 2 * kPi * 60, 2 * kPi * 2000);
  const double onset_hz = omega_c / (2 * kPi);
  ASSERT_LT(eccentricity(omega_c, load), 0.756);

  const Model model = build_model(short_bearing_rotor(kRotorMass, kGravity));
  const CampbellResult r = test::sweep_around_onset(model, onset_hz, 2);
  for (const SpeedStatus& s : r.status) EXPECT_TRUE(s.ok) << s.message;
  ASSERT_TRUE(r.onset);
  EXPECT_FALSE(r.onset_below_range);
  // Coefficients by central differences (truncation ~(h/c)^2 = 1e-8 relative, bearing.cc)
  // and an equilibrium to 1e-10 move the threshold by ~1e-7 relative (observed 1.3e-7);
  // the bisection tolerance is 1e-8. 1e-6 keeps a factor ~8 over the observed error.
  EXPECT_NEAR(r.onset->speed_hz, onset_hz, 1e-6 * onset_hz);
  EXPECT_EQ(r.modes[r.onset->mode_id].whirl[0], Whirl::kForward);
}

TEST(LundShortBearing, StableAtAnyMassAboveEccentricity0756) {
  // At eps = 0.8 (speed from the load relation) gamma^2 < 0: stable for any rotor mass at the
  // same static load (gravity scaled so that m g = f).
  const double load = kRotorMass * kGravity;
  const double omega = bisect([&](double w) { return eccentricity(w, load) - 0.8; }, 1.0, 1e5);
  ASSERT_LT(lund_threshold(0.8).gamma2, 0.0);
  for (double factor : {1.0, 100.0, 1e4}) {
    const Model model = build_model(short_bearing_rotor(kRotorMass * factor, kGravity / factor));
    const ModalResult r = solve_modes(linearize_at_equilibrium(model, omega / (2 * kPi)));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(r.stable()) << "mass x" << factor;
  }
}

}  // namespace
}  // namespace whirl
