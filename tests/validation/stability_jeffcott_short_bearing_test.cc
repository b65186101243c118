// Validation: stability threshold of a flexible Jeffcott rotor in short (Ocvirk, pi-film)
// journal bearings, through equilibrium -> FD linearization -> run_campbell, against the
// series-spring form of Lund's criterion, over shaft stiffnesses from nearly rigid to soft.
//
// Rotor: disk of mass m on a massless shaft of stiffness k_s to a massless journal in the
// bearing; by symmetry this is one half of a disk 2m centred on a shaft 2 k_s between two
// identical bearings (cylindrical mode). The journal carries the static load f = m g.
// Derivation (Lund 1966, 1987 "Review of the concept of dynamic coefficients", J. Tribol. 109;
// Childs, Turbomachinery Rotordynamics, 1993, Ch. 3): with the film linearized,
// F = -K x_j - C x_j', disk x_d and journal x_j obey
//   m x_d'' + k_s (x_d - x_j) = 0,        k_s (x_j - x_d) + K x_j + C x_j' = 0   (massless journal).
// At the threshold lambda = i nu: the disk gives x_d = k_s / (k_s - m nu^2) x_j, and the journal
//   (K + i nu C - k_eq I) x_j = 0   with   k_eq = k_s m nu^2 / (k_s - m nu^2),
// i.e. the film sees the disk's inertia through the shaft spring, 1/k_eq = 1/(m nu^2) - 1/k_s.
// This is Lund's neutral-whirl determinant with k_eq in place of m nu^2 (rigid rotor, k_s -> inf),
// so k_eq = K_eff = kappa f / c and nu = gamma Omega with kappa(eps), gamma^2(eps) of the film
// alone (short_bearing_stability.h, Friswell et al. 2010 Sec. 5.5-5.6), and the threshold is
//   m gamma^2 Omega^2 = k_s K_eff / (k_s + K_eff):
// the shaft stiffness in series with the film's effective stiffness. It is evaluated here from
// the closed-form coefficients and a bisection on Omega, independently of whirl's code.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "support/short_bearing_stability.h"
#include "stability/campbell.h"
#include "stability/operating_point.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
const test::ShortBearingGeometry kGeometry;
// Threshold speeds are searched in 60..2000 Hz: below 60 Hz the static eccentricity under this
// load exceeds ~0.756 (gamma^2 < 0, stable), so both criteria change sign once in between.
constexpr double kBracketLow = 2 * kPi * 60, kBracketHigh = 2 * kPi * 2000;

CaseSpec jeffcott_rotor(double shaft_stiffness) {
  CaseSpec spec;
  spec.rotor.gravity = {0.0, -test::kGravity};
  NodeSpec journal, disk;
  journal.name = "journal";
  journal.mass = 0.0;
  disk.name = "disk";
  disk.x = 0.1;
  disk.mass = test::kRotorMass;
  spec.rotor.nodes = {journal, disk};
  SpringSpec shaft;
  shaft.node_a = 0;
  shaft.node_b = 1;
  shaft.stiffness = shaft_stiffness;
  spec.rotor.springs.push_back(shaft);
  spec.bearings.push_back(test::short_bearing(kGeometry, 0));
  return spec;
}

struct Threshold {
  double speed_hz, whirl_hz, eccentricity;
};

// The series-spring threshold: m gamma^2 Omega^2 = k_s K_eff / (k_s + K_eff) at eps(Omega).
Threshold series_spring_threshold(double shaft_stiffness) {
  const double load = test::kRotorMass * test::kGravity, f_over_c = load / kGeometry.clearance;
  auto margin = [&](double w) {
    const test::LundThreshold l =
        test::lund_threshold(test::static_eccentricity(kGeometry, w, load));
    const double k_eff = l.kappa * f_over_c;
    return test::kRotorMass * l.gamma2 * w * w - shaft_stiffness * k_eff / (shaft_stiffness + k_eff);
  };
  const double omega = test::bisect(margin, kBracketLow, kBracketHigh);
  const double eps = test::static_eccentricity(kGeometry, omega, load);
  return {omega / (2 * kPi), std::sqrt(test::lund_threshold(eps).gamma2) * omega / (2 * kPi), eps};
}

TEST(JeffcottShortBearing, NearlyRigidShaftRecoversLundsRigidRotorThreshold) {
  // Self-check of the series form: it reduces to m c Omega^2 / f = kappa / gamma^2 as
  // k_s -> inf; at k_s = 1e12 N/m (3e5 x the film's K_eff ~ 3.2e6 N/m) the threshold moves by
  // O(K_eff / k_s) ~ 3e-6 relative, inside the 1e-4 asked.
  const double rigid =
      test::rigid_rotor_threshold(kGeometry, test::kRotorMass, test::kRotorMass * test::kGravity,
                                     kBracketLow, kBracketHigh);
  EXPECT_NEAR(series_spring_threshold(1e12).speed_hz, rigid / (2 * kPi), 1e-4 * rigid / (2 * kPi));
}

TEST(JeffcottShortBearing, OnsetEqualsSeriesSpringLundCriterion) {
  // k_s from nearly rigid (600 x the film's effective stiffness, K_eff ~ 3.2e6 N/m here) to soft
  // (1/6 of it): the threshold falls from the rigid-rotor value (184 Hz, eps 0.567) towards
  // sqrt(k_s/m) / gamma (89 Hz, eps 0.687 at k_s = 5e5 N/m).
  double previous_hz = std::numeric_limits<double>::infinity();
  for (double shaft_stiffness : {2e9, 5e7, 1e7, 3e6, 1e6, 5e5}) {
    SCOPED_TRACE(::testing::Message() << "k_s = " << shaft_stiffness << " N/m");
    const Threshold expected = series_spring_threshold(shaft_stiffness);
    ASSERT_LT(expected.eccentricity, 0.756);  // below the limit where gamma^2 < 0
    EXPECT_LT(expected.speed_hz, previous_hz);  // a softer shaft lowers the threshold
    previous_hz = expected.speed_hz;

    const Model model = build_model(jeffcott_rotor(shaft_stiffness));
    // Disk whirl (forward, backward) and the first-order journal roots: at most 4 modes.
    const CampbellResult r = test::sweep_around_onset(model, expected.speed_hz, 4);
    for (const SpeedStatus& s : r.status) EXPECT_TRUE(s.ok) << s.message;
    ASSERT_TRUE(r.onset);
    EXPECT_FALSE(r.onset_below_range);
    EXPECT_TRUE(r.onset->refined) << r.onset->message;
    // As for the rigid rotor (stability_lund_short_bearing_test.cc): central-difference
    // coefficients (truncation ~(h/c)^2 = 1e-8 relative), an equilibrium to 1e-10 and a
    // bisection to 1e-8 move the threshold by ~1e-7; the series spring only lowers the
    // sensitivity to the film (dOmega/Omega ~ K_eff/(k_s + K_eff) dK/K on the soft side).
    // Observed: 1.1e-7 to 2.0e-7 on the speed, <= 9e-8 on the frequency; 1e-6 keeps a factor 5.
    EXPECT_NEAR(r.onset->speed_hz, expected.speed_hz, 1e-6 * expected.speed_hz);
    EXPECT_NEAR(r.onset->frequency_hz, expected.whirl_hz, 1e-6 * expected.whirl_hz);
    EXPECT_EQ(r.modes[r.onset->mode_id].whirl[0], Whirl::kForward);
  }
}

}  // namespace
}  // namespace whirl
