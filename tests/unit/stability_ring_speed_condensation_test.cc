// Unit tests of RingSpeedCondensation (stability/ring_speed_condensation.h) through
// solve_modes: a hand-written pencil with an algebraic ring speed against its closed-form
// reduced characteristic polynomial and the full pencil's residual, and the loaded floating
// ring of the CLI probe (0.5 kg journal, J_R = 0) against the limit J_R -> 0.
#include "stability/ring_speed_condensation.h"

#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <memory>

#include "io/case_reader.h"
#include "model/model.h"
#include "stability/campbell.h"
#include "stability/modal_solver.h"
#include "stability/operating_point.h"
#include "support/dense_system.h"

namespace whirl {
namespace {

// DOF 0: x with m x'' + c x' + k x + e w = 0; DOF 1: a ring angle whose speed w obeys the
// algebraic row f x' + d w + g x = 0 (no mass, no stiffness column).
constexpr double kM = 2.0, kC = 3.0, kK = 5e4, kE = 40.0, kD = 1e-3, kF = 2e-4, kG = -1.5;

LinearSystem algebraic_ring(double inertia) {
  Eigen::MatrixXd m{{kM, 0.0}, {0.0, inertia}}, c{{kC, kE}, {kF, kD}}, k{{kK, 0.0}, {kG, 0.0}};
  LinearSystem s = test::dense_system(m, c, k);
  s.ring_angle_dofs = {1};
  return s;
}

// w = -(f s + g) x / d gives m s^2 + (c - e f / d) s + (k - e g / d) = 0, here an
// underdamped pair (c - e f/d = -5 < 0: growing, 1/s).
TEST(RingSpeedCondensation, EigenvaluesAreTheReducedPolynomialsRoots) {
  const ModalResult r = solve_modes(algebraic_ring(0.0));
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.modes.size(), 1u);  // no zero eigenvalue of the angle, no infinite one
  EXPECT_EQ(r.rigid_filtered, 0);
  const double c_red = kC - kE * kF / kD, k_red = kK - kE * kG / kD;
  const std::complex<double> root =
      (-c_red + std::sqrt(std::complex<double>(c_red * c_red - 4 * kM * k_red))) / (2 * kM);
  EXPECT_NEAR(std::abs(r.modes[0].eigenvalue - root), 0.0, 1e-12 * std::abs(root));
  EXPECT_TRUE(r.modes[0].growing);
  // The restored ring angle w / lambda makes the full pencil's residual vanish.
  const LinearSystem s = algebraic_ring(0.0);
  const std::complex<double> l = r.modes[0].eigenvalue;
  const Eigen::MatrixXcd p = (l * l) * Eigen::MatrixXd(s.mass) + l * Eigen::MatrixXd(s.damping) +
                             Eigen::MatrixXd(s.stiffness);
  EXPECT_LT((p * r.modes[0].shape).norm(), 1e-9 * p.norm());
}

// A small inertia adds one fast real mode near -d/J and moves the others by O(J).
TEST(RingSpeedCondensation, IsTheLimitOfVanishingInertia) {
  ModalOptions o;
  o.modes = 1;
  const ModalResult zero = solve_modes(algebraic_ring(0.0), o), small = solve_modes(algebraic_ring(1e-12), o);
  ASSERT_TRUE(zero.ok() && small.ok());
  EXPECT_NEAR(std::abs(zero.modes[0].eigenvalue - small.modes[0].eigenvalue), 0.0,
              1e-6 * std::abs(zero.modes[0].eigenvalue));
}

TEST(RingSpeedCondensation, SingularRingDampingThrows) {
  LinearSystem s = algebraic_ring(0.0);
  s.damping = test::dense_system(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd{{kC, kE}, {kF, 0.0}},
                                 Eigen::MatrixXd::Identity(2, 2)).damping;
  EXPECT_THROW(solve_modes(s), std::invalid_argument);
}

// The probe's loaded floating ring (docs/numerics.md, "Massless floating rings in the
// eigenanalysis"): with J_R = 0 the old solver took the algebraic row's round-off image
// (+-8e10 1/s) for a mode and flipped the verdict with the speed. Now every mode is finite,
// 480 Hz is stable, and the onset is the limit of small inertias (the J_R = 1e-13 onset).
constexpr const char* kLoadedRing = R"(
[case]
name = "loaded-ring"
[rotor]
gravity = [0.0, -9.81]
[[rotor.nodes]]
name = "journal"
x = 0.0
mass = "0.5 kg"
[[bearings]]
name = "ring"
at = "journal"
type = "floating_ring"
ring_mass = "5 g"
ring_polar_inertia = 0.0
[bearings.inner]
radius = "5 mm"
length = "5 mm"
clearance = "15 um"
viscosity = "8 mPa s"
model = "short"
[bearings.outer]
radius = "8 mm"
length = "6 mm"
clearance = "40 um"
viscosity = "8 mPa s"
model = "short"
[campbell]
modes = 6
)";

double loaded_ring_onset(double inertia) {
  const Model model = build_model(read_case_string(
      kLoadedRing, "ring.toml", {fmt::format("bearings.0.ring_polar_inertia={}", inertia)}));
  CampbellOptions o;
  o.speeds_hz = {400.0, 550.0, 700.0};
  o.modal.modes = 6;
  const CampbellResult r = run_campbell(
      [&model]() -> Linearizer {
        auto l = std::make_shared<EquilibriumLinearizer>(model);
        return [l](double speed_hz) { return (*l)(speed_hz); };
      },
      o);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.onset && r.onset->refined);
  return r.onset ? r.onset->speed_hz : 0.0;
}

TEST(RingSpeedCondensation, LoadedRingOnsetIsTheZeroInertiaLimit) {
  const Model model = build_model(read_case_string(kLoadedRing, "ring.toml"));
  ModalOptions o;
  o.modes = 6;
  const ModalResult r = solve_modes(linearize_at_equilibrium(model, 480.0), o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.stable());
  for (const Mode& m : r.modes) EXPECT_LT(std::abs(m.eigenvalue), 1e7);
  // Measured: 605.8213 Hz at J_R = 0, 605.8231 / 605.8392 / 605.998 Hz at 1e-12 / 1e-11 /
  // 1e-10 kg m^2 (linear in J_R); 1e-13 is 2e-4 Hz off, well inside 1e-5 relative.
  const double onset = loaded_ring_onset(0.0);
  EXPECT_NEAR(onset, loaded_ring_onset(1e-13), 1e-5 * onset);
  EXPECT_NEAR(onset, 605.82, 0.01);
}

}  // namespace
}  // namespace whirl
