// Validation: whirl direction and gyroscopic splitting of a rigid disk on a massless shaft.
//
// DOFs (y, z, theta_y, theta_z) of a central disk (mass m, diametral inertia I_d, polar
// inertia I_p) with translational stiffness k_t and tilt stiffness k_r, uncoupled for a
// central disk (Friswell et al., Dynamics of Rotating Machines, 2010, Ch. 3, rigid rotor
// with gyroscopic couples; derived here from the angular momentum): the tilt equations are
//   I_d th_y'' + Omega I_p th_z' + k_r th_y = 0,   I_d th_z'' - Omega I_p th_y' + k_r th_z = 0
// (angular momentum H_y = I_d th_y' + I_p Omega th_z, H_z = I_d th_z' - I_p Omega th_y for
// spin Omega about +x). With phi = th_y + i th_z:  I_d phi'' - i Omega I_p phi' + k_r phi = 0,
// phi = exp(i w t):  I_d w^2 - I_p Omega w - k_r = 0,
//   w = [I_p Omega +- sqrt(I_p^2 Omega^2 + 4 I_d k_r)] / (2 I_d):
// the root w > 0 is forward whirl (from +y toward +z) and rises with speed, the root w < 0
// is backward with |w| falling. The orbit of the axis (n_y, n_z) = (th_z, -th_y) turns the
// same way as (th_y, th_z), so the pair (th_y, th_z) is labelled like the translations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stability/campbell.h"
#include "support/dense_system.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMass = 10.0, kDiametral = 0.04, kPolar = 0.07, kTrans = 4e6, kTilt = 3e5;

LinearSystem disk(double speed_hz) {
  const double omega = kTwoPi * speed_hz;
  Eigen::Matrix4d m = Eigen::Vector4d(kMass, kMass, kDiametral, kDiametral).asDiagonal();
  Eigen::Matrix4d k = Eigen::Vector4d(kTrans, kTrans, kTilt, kTilt).asDiagonal();
  Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
  c(2, 3) = omega * kPolar;
  c(3, 2) = -omega * kPolar;
  return test::dense_system(m, c, k, {{0, 1}, {2, 3}}, speed_hz);
}

// Forward (+) and backward (-) tilt frequencies in Hz (magnitudes).
double tilt_hz(double speed_hz, int sign) {
  const double omega = kTwoPi * speed_hz;
  const double root = std::sqrt(std::pow(kPolar * omega, 2) + 4 * kDiametral * kTilt);
  return (root + sign * kPolar * omega) / (2 * kDiametral) / kTwoPi;
}

const Mode* nearest(const ModalResult& r, double frequency_hz) {
  const Mode* best = nullptr;
  for (const Mode& m : r.modes)
    if (!best || std::abs(m.frequency_hz - frequency_hz) < std::abs(best->frequency_hz - frequency_hz))
      best = &m;
  return best;
}

TEST(GyroscopicDisk, ForwardTiltModeRisesAndIsLabelledForward) {
  // Undamped, well-separated roots: machine-precision eigenvalues; 1e-10 relative covers the
  // shift-inverted dense solution (backward error ~1e-15 times the spread of |lambda|).
  constexpr double kTol = 1e-10;
  for (double speed : {50.0, 200.0, 400.0}) {
    const ModalResult r = solve_modes(disk(speed));
    ASSERT_TRUE(r.ok());
    const Mode* f = nearest(r, tilt_hz(speed, +1));
    const Mode* b = nearest(r, tilt_hz(speed, -1));
    EXPECT_NEAR(f->frequency_hz, tilt_hz(speed, +1), kTol * f->frequency_hz);
    EXPECT_NEAR(b->frequency_hz, tilt_hz(speed, -1), kTol * b->frequency_hz);
    EXPECT_EQ(f->whirl, Whirl::kForward) << speed;
    EXPECT_EQ(b->whirl, Whirl::kBackward) << speed;
  }

  // Through the sweep: the tracked forward tilt mode keeps its id, rises, stays forward.
  CampbellOptions o;
  for (int i = 1; i <= 10; ++i) o.speeds_hz.push_back(40.0 * i);
  o.modal.modes = 4;
  const CampbellResult r = run_campbell(disk, o);
  ASSERT_TRUE(r.ok());
  const TrackedMode* forward = nullptr;
  for (const TrackedMode& t : r.modes)
    if (std::abs(t.frequency_hz[0] - tilt_hz(40.0, +1)) < 1e-6 * tilt_hz(40.0, +1)) forward = &t;
  ASSERT_NE(forward, nullptr);
  for (size_t k = 0; k < r.speeds_hz.size(); ++k) {
    EXPECT_NEAR(forward->frequency_hz[k], tilt_hz(r.speeds_hz[k], +1), 1e-8 * forward->frequency_hz[k]);
    EXPECT_EQ(forward->whirl[k], Whirl::kForward);
    if (k > 0) {
      EXPECT_GT(forward->frequency_hz[k], forward->frequency_hz[k - 1]);
    }
  }
}

}  // namespace
}  // namespace whirl
