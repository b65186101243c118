// Unit tests of the mode labels (stability/mode_labels.h) through build_model -> linearize ->
// solve_modes, on models whose answer is known: a rigid rotor on two soft bearings (the
// cylindrical and conical rigid-body modes, at their closed-form frequencies), a slender shaft
// on stiff bearings (bending, at the pinned-pinned beam frequency), and a journal held by a stiff
// spring in a floating ring (the ring modes; the rotor's own mode is not one), and the Jeffcott
// rotor of paper App. A.1 on massless journals in short films (the journals' 0.5X film modes
// are whirl, not bending, while its ~sqrt(k/m) mode bends); plus the prevailing label of a
// tracked mode (stability/campbell.h).
#include "stability/mode_labels.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "io/case_reader.h"
#include "stability/campbell.h"
#include "stability/operating_point.h"
#include "support/laval_case.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSteelDensity = 7850.0, kSteelModulus = 210e9;

// A uniform steel shaft from 0 to `length` in `elements` elements on two linear isotropic
// bearings of stiffness k at its ends.
std::string shaft_on_two_bearings(double length, double diameter, int elements, double k) {
  std::string text = fmt::format(R"(
[materials.steel]
youngs_modulus = {}
poisson_ratio = 0.3
density = {}
[rotor]
gravity = [0.0, 0.0]
[[rotor.shaft]]
from = 0.0
to = {}
elements = {}
outer_diameter = {}
material = "steel"
)", kSteelModulus, kSteelDensity, length, elements, diameter);
  for (double at : {0.0, length})
    text += fmt::format(R"(
[[bearings]]
at = {}
type = "linear"
stiffness = [[{}, 0.0], [0.0, {}]]
)", at, k, k);
  return text;
}

ModalResult modes_at(const std::string& text, double speed_hz, int count) {
  const Model model = build_model(read_case_string(text, "labels.toml"));
  ModalOptions o;
  o.modes = count;
  const ModalResult r = solve_modes(linearize_at_equilibrium(model, speed_hz), o);
  EXPECT_TRUE(r.ok()) << r.message;
  return r;
}

TEST(ModeLabels, RigidRotorOnTwoBearingsHasCylindricalThenConicalModes) {
  // L = 0.3 m, d = 60 mm (m = 6.66 kg) on k = 1e6 N/m each end: rigid-body whirl at
  // w_cyl = sqrt(2k/m) = 87 Hz (journals in phase) and w_con = sqrt(2 k (L/2)^2 / I_d) = 149 Hz
  // with I_d = m (L^2/12 + d^2/16) (journals out of phase); free-free bending at
  // 22.37/L^2 sqrt(EI/rho A) = 3.1 kHz, so the shaft strain stays ~(149/3100)^2 ~ 2e-3 of the
  // energy and the frequencies within ~0.3 % of the rigid-body values (gyroscopic splitting at
  // 10 Hz: ~0.2 %); 1 % is asked.
  const double length = 0.3, d = 0.06, k = 1e6;
  const double mass = kSteelDensity * kPi * d * d / 4 * length;
  const double id = mass * (length * length / 12 + d * d / 16);
  const double f_cyl = std::sqrt(2 * k / mass) / (2 * kPi);
  const double f_con = std::sqrt(2 * k * length * length / 4 / id) / (2 * kPi);
  const ModalResult r = modes_at(shaft_on_two_bearings(length, d, 6, k), 10.0, 4);
  ASSERT_EQ(r.modes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(::testing::Message() << "mode " << i << " at " << r.modes[i].frequency_hz << " Hz");
    const bool cylindrical = i < 2;
    EXPECT_NEAR(r.modes[i].frequency_hz, cylindrical ? f_cyl : f_con, 0.01 * (cylindrical ? f_cyl : f_con));
    EXPECT_EQ(r.modes[i].label, cylindrical ? ModeLabel::kCylindrical : ModeLabel::kConical);
  }
}

TEST(ModeLabels, SlenderShaftOnStiffBearingsBends) {
  // L = 1 m, d = 20 mm on k = 1e10 N/m (the shaft's own lateral stiffness 48 EI / L^3 ~ 8e4 N/m):
  // pinned-pinned bending, f_n = (n pi / L)^2 sqrt(EI / rho A) / 2 pi: 40.6 Hz and 162 Hz
  // (Euler-Bernoulli; Timoshenko shear and rotary inertia at L/d = 50 lower them by < 0.1 %,
  // the 20 elements by less, the bearings' compliance by ~1e-5): 1 % is asked. The journals
  // barely move (in phase for n = 1), so the label must come from the strain energy.
  const double length = 1.0, d = 0.02, k = 1e10;
  const double ei = kSteelModulus * kPi * std::pow(d, 4) / 64, rho_a = kSteelDensity * kPi * d * d / 4;
  const ModalResult r = modes_at(shaft_on_two_bearings(length, d, 20, k), 1.0, 4);
  ASSERT_EQ(r.modes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(::testing::Message() << "mode " << i << " at " << r.modes[i].frequency_hz << " Hz");
    const int n = i < 2 ? 1 : 2;
    const double f = std::pow(n * kPi / length, 2) * std::sqrt(ei / rho_a) / (2 * kPi);
    EXPECT_NEAR(r.modes[i].frequency_hz, f, 0.01 * f);
    EXPECT_EQ(r.modes[i].label, ModeLabel::kBending);
  }
}

TEST(ModeLabels, FloatingRingAroundAHeldJournalWhirlsAlone) {
  // A 0.1 kg journal on a 1e8 N/m spring to ground, in a floating ring (3 g, short films, the
  // turbocharger's sizes) at 300 Hz. The films (~1e6 N/m) move the journal by ~1e-2 of the
  // ring in the ring's modes: the ring holds all but ~(0.1 kg / 3 g) 1e-4 ~ 3e-3 of their
  // kinetic energy. The journal's own mode (sqrt(k/M) = 5.03 kHz) is no ring mode, and with
  // the spring to ground counted as a support, not shaft strain, it is no bending mode either
  // (one journal: neither cylindrical nor conical).
  const std::string text = R"(
[rotor]
gravity = [0.0, -9.81]
[[rotor.nodes]]
name = "journal"
x = 0.0
mass = 0.1
[[rotor.springs]]
between = ["journal", "ground"]
stiffness = 1e8
[[bearings]]
at = "journal"
type = "floating_ring"
ring_mass = "3 g"
[bearings.inner]
radius = "3.75 mm"
length = "5 mm"
clearance = "12.5 um"
viscosity = "7 mPa s"
[bearings.outer]
radius = "6.5 mm"
length = "8 mm"
clearance = "35 um"
viscosity = "7 mPa s"
)";
  const ModalResult r = modes_at(text, 300.0, 8);
  const double f_journal = std::sqrt(1e8 / 0.1) / (2 * kPi);
  int ring_modes = 0, journal_modes = 0;
  for (const Mode& m : r.modes) {
    SCOPED_TRACE(::testing::Message() << m.frequency_hz << " Hz, " << to_string(m.label));
    // The films shift the journal's mode by O(K_film / k) ~ 1e-2 (observed -1.4 %).
    if (std::abs(m.frequency_hz - f_journal) < 0.05 * f_journal) {
      ++journal_modes;
      EXPECT_EQ(m.label, ModeLabel::kNone);
    } else if (m.frequency_hz > 0.0) {
      ++ring_modes;
      EXPECT_EQ(m.label, ModeLabel::kRingWhirl);
    }
  }
  EXPECT_EQ(journal_modes, 2);  // forward and backward
  EXPECT_GE(ring_modes, 1);
}

TEST(ModeLabels, FilmModesOfMasslessJournalsWhirlWhileTheShaftModeBends) {
  // The Laval rotor of paper App. A.1 (tests/support/laval_case.h): disk m = 2.5 kg between
  // two shaft springs k_s = 3e6 N/m, massless journals in identical short films, symmetric, so
  // every mode has its journals exactly in phase (q_l = q_r = q_j) or out of phase. Derivation:
  // the disk's row of the eigen-problem, m lambda^2 q_d + k_s (2 q_d - q_l - q_r) = 0, gives
  // - in phase: q_d = q_j / (1 + lambda^2 / w_n^2), w_n^2 = 2 k_s / m (246.5 Hz, the bending
  //   speed with the journals held), strain V_s = 2 k_s |q_d - q_j|^2 and kinetic
  //   |lambda|^2 m |q_d|^2, so kinetic_to_strain = w_n^2 / |lambda|^2 for any such mode;
  // - out of phase: q_d = 0 (the disk stands still), kinetic_to_strain = 0.
  // So the film modes, in which the journals whirl with the disk nearly still (|q_d| < |q_j| / 2),
  // are never bending: out of phase conical, in phase cylindrical (the paper's "cylindrical
  // rigid-body whirl mode at half the current rotational frequency", Sec. 3.1), although the
  // shaft springs hold most of their potential energy; and the modes in which the disk swings
  // on the springs between journals that the films nearly hold (|q_d| > 2 |q_j|) bend. Speeds
  // below the bending speed (150 Hz, where only the out-of-phase film mode has the disk still)
  // and above it (800, 1600 Hz; not near 400 Hz, where the in-phase film mode has
  // |q_d| ~ |q_j| / 2 and kinetic_to_strain ~ 1/2, the thresholds).
  test::LavalCase c;
  c.unbalance = false;
  const Model model = build_model(test::laval_case(c));
  const double w_n = std::sqrt(2 * 3e6 / 2.5), f_n = w_n / (2 * kPi);
  const int disk = model.rotor.nodes[1].first_dof;
  ModalOptions o;
  o.modes = 6;
  for (double speed_hz : {150.0, 800.0, 1600.0}) {
    SCOPED_TRACE(::testing::Message() << "at " << speed_hz << " Hz");
    const LinearSystem s = linearize_at_equilibrium(model, speed_hz);
    const ModalResult r = solve_modes(s, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(s.journal_pairs.size(), 2u);
    int film_modes = 0, half_speed_film_modes = 0, bending_near_w_n = 0;
    for (const Mode& m : r.modes) {
      if (m.frequency_hz <= 0.0) continue;
      SCOPED_TRACE(::testing::Message() << "mode at " << m.frequency_hz << " Hz, " << to_string(m.label));
      const ModeEnergy e = mode_energy(m.shape, m.eigenvalue, s);
      const auto amplitude = [&](int y) {
        return std::hypot(std::abs(m.shape(y)), std::abs(m.shape(y + 1)));
      };
      const double disk_ratio = amplitude(disk) / amplitude(s.journal_pairs.front().first);
      // Equal films (both at the same equilibrium to 1e-10 of the load) and the dense
      // eigen-solution's roundoff: the symmetry holds to ~1e-10, the identity is the disk's row
      // of the eigen-problem (observed to <= 2e-14 relative); 1e-9.
      ASSERT_GT(std::abs(e.journal_phase), 1.0 - 1e-9);
      const bool in_phase = e.journal_phase > 0.0;
      if (in_phase)
        EXPECT_NEAR(e.kinetic_to_strain, w_n * w_n / std::norm(m.eigenvalue), 1e-9 * e.kinetic_to_strain);
      else
        EXPECT_LT(e.kinetic_to_strain, 1e-9);
      if (disk_ratio < 0.5) {
        EXPECT_EQ(m.label, in_phase ? ModeLabel::kCylindrical : ModeLabel::kConical)
            << "strain share " << e.strain;
        ++film_modes;
        if (std::abs(m.frequency_hz - 0.5 * speed_hz) < 0.15 * 0.5 * speed_hz) ++half_speed_film_modes;
      }
      if (disk_ratio > 2.0) {
        EXPECT_EQ(m.label, ModeLabel::kBending) << "kinetic/strain " << e.kinetic_to_strain;
        if (std::abs(m.frequency_hz - f_n) < 0.1 * f_n) ++bending_near_w_n;
      }
    }
    // Not vacuous (counts observed): the out-of-phase film mode at every speed; above twice the
    // bending speed the in-phase one too, both within 15 % of 0.5X (observed 0.50-0.56X); a
    // bending mode within 10 % of w_n at every speed (observed 0.95-0.99 w_n: the films'
    // compliance lowers it, most at 150 Hz).
    EXPECT_GE(film_modes, speed_hz > 2 * f_n ? 2 : 1);
    if (speed_hz > 2 * f_n) {
      EXPECT_EQ(half_speed_film_modes, 2);
    }
    EXPECT_GE(bending_near_w_n, 1);
  }
}

TEST(ModeLabels, EnergySharesOfAHandBuiltSystem) {
  // Ring pair (2, 3) of mass 1 beside a rotor pair (0, 1) of mass 3; K_s on the rotor only.
  LinearSystem s;
  s.mass = Eigen::Vector4d(3.0, 3.0, 1.0, 1.0).asDiagonal().toDenseMatrix().sparseView();
  s.stiffness = Eigen::Vector4d(4.0, 4.0, 2.0, 2.0).asDiagonal().toDenseMatrix().sparseView();
  s.strain_stiffness = Eigen::Vector4d(1.0, 1.0, 0.0, 0.0).asDiagonal().toDenseMatrix().sparseView();
  s.ring_pairs = {{2, 3}};
  s.journal_pairs = {{0, 1}, {2, 3}};
  Eigen::VectorXcd q(4);
  q << 1.0, std::complex<double>(0.0, -1.0), -2.0, std::complex<double>(0.0, 2.0);
  const std::complex<double> lambda(-1.0, 2.0);
  const ModeEnergy e = mode_energy(q, lambda, s);
  EXPECT_DOUBLE_EQ(e.ring_kinetic, 8.0 / 14.0);       // 1 * 8 / (3 * 2 + 1 * 8)
  EXPECT_DOUBLE_EQ(e.strain, 2.0 / (2.0 + 22.0));     // K_s: 2; K - K_s: 3 * 2 + 2 * 8
  EXPECT_DOUBLE_EQ(e.kinetic_to_strain, 5.0 * 14.0 / 2.0);  // |lambda|^2 = 5
  EXPECT_DOUBLE_EQ(e.journal_phase, -1.0);            // opposite orbits
  EXPECT_EQ(label_mode(q, lambda, s), ModeLabel::kRingWhirl);

  // Without the ring and with all stiffness shaft strain (strain share 1, kinetic 14, V_s 24):
  // bending only where the kinetic energy carries more than half the strain energy,
  // |lambda|^2 > 12 / 14; below, the journals whirl against the shaft: conical (opposite orbits).
  s.ring_pairs.clear();
  s.strain_stiffness = s.stiffness;
  EXPECT_DOUBLE_EQ(mode_energy(q, lambda, s).strain, 1.0);
  EXPECT_EQ(label_mode(q, {0.0, 0.9}, s), ModeLabel::kConical);   // 0.81 * 14 / 24 = 0.47
  EXPECT_EQ(label_mode(q, {0.0, 0.95}, s), ModeLabel::kBending);  // 0.9025 * 14 / 24 = 0.53
}

TEST(ModeLabels, TrackedModeTakesItsPrevailingLabel) {
  TrackedMode m;
  m.label = {ModeLabel::kNone, ModeLabel::kConical, ModeLabel::kBending, ModeLabel::kBending,
             ModeLabel::kConical, ModeLabel::kNone};
  EXPECT_EQ(dominant_label(m), ModeLabel::kConical);  // a tie goes to the first seen
  m.label.push_back(ModeLabel::kBending);
  EXPECT_EQ(dominant_label(m), ModeLabel::kBending);
  m.label.assign(3, ModeLabel::kNone);
  EXPECT_EQ(dominant_label(m), ModeLabel::kNone);
}

}  // namespace
}  // namespace whirl
