// Validation: onset speed of a Jeffcott rotor destabilized by cross-coupled stiffness,
// through run_campbell (coarse grid, tracking, crossing, bisection), against the closed form.
//
// Rotor: point mass m, isotropic stiffness k, viscous damping c, cross-coupled stiffness
// q Omega (e.g. the destabilizing term of seals/fluid films, Childs, Turbomachinery
// Rotordynamics, 1993, Sec. 1.6; Vance et al., Machinery Vibration and Rotordynamics, 2010,
// Sec. 5.3):
//   m y'' + c y' + k y + q Omega z = 0,   m z'' + c z' + k z - q Omega y = 0.
// With r = y + i z (forward whirl r = exp(i w t), w > 0, turns from +y toward +z):
//   m r'' + c r' + (k - i q Omega) r = 0,   m lambda^2 + c lambda + k - i q Omega = 0.
// At the stability threshold lambda = i w: real part  k - m w^2 = 0  -> w = w_n = sqrt(k/m);
// imaginary part  c w - q Omega = 0  -> Omega_onset = c w_n / q (rad/s), and only the
// forward root (w > 0) can satisfy it: the backward mode stays stable at every speed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stability/campbell.h"
#include "support/dense_system.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMass = 2.0, kStiffness = 1e6, kDamping = 200.0, kCross = 250.0;

LinearSystem jeffcott(double speed_hz) {
  const double omega = kTwoPi * speed_hz;
  Eigen::Matrix2d m = kMass * Eigen::Matrix2d::Identity(),
                  c = kDamping * Eigen::Matrix2d::Identity(), k;
  k << kStiffness, kCross * omega, -kCross * omega, kStiffness;
  return test::dense_system(m, c, k, {{0, 1}}, speed_hz);
}

TEST(JeffcottCrossCoupling, OnsetSpeedMatchesClosedForm) {
  const double wn = std::sqrt(kStiffness / kMass);
  const double onset_hz = kDamping * wn / kCross / kTwoPi;  // 90.03 Hz
  CampbellOptions o;
  for (int i = 0; i < 8; ++i) o.speeds_hz.push_back(10.0 + 40.0 * i);  // 10..290 Hz, coarse
  o.modal.modes = 2;
  o.threads = 2;
  const CampbellResult r = run_campbell(jeffcott, o);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.onset.has_value());
  EXPECT_FALSE(r.onset_below_range);
  // Bisection to speed_tolerance = 1e-8 plus linear interpolation of the real part in the
  // final bracket: the closed form must hold to 1e-6 relative.
  constexpr double kTol = 1e-6;
  EXPECT_NEAR(r.onset->speed_hz, onset_hz, kTol * onset_hz);
  EXPECT_NEAR(r.onset->frequency_hz, wn / kTwoPi, kTol * wn / kTwoPi);
  EXPECT_TRUE(r.onset->refined);
  // One crossing only: the forward mode; the backward mode is stable throughout.
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings[0].to, CrossingDirection::kToUnstable);
  const int id = r.onset->mode_id;
  for (const TrackedMode& t : r.modes)
    for (size_t k = 0; k < r.speeds_hz.size(); ++k) {
      ASSERT_FALSE(std::isnan(t.real_part[k])) << "mode " << t.id << " lost at " << r.speeds_hz[k];
      EXPECT_EQ(t.whirl[k], t.id == id ? Whirl::kForward : Whirl::kBackward);
      if (t.id != id) {
        EXPECT_LT(t.real_part[k], 0.0);
      }
    }
  EXPECT_EQ(r.modes.size(), 2u);
}

}  // namespace
}  // namespace whirl
