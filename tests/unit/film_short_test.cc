// ShortFilm: physical laws the short film must obey for any state (torque balance,
// frame invariance, dissipation by squeeze, surface swap of a profile), its peak pressure
// (Ocvirk), the closed form of a circular film against the quadrature, and the specs it
// rejects.
#include "film/short_film.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/film_spec.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.02, kL = 0.01, kC = 50e-6, kEta = 0.01;

FilmSpec spec(std::optional<ProfileSpec> profile = std::nullopt) {
  FilmSpec s = test::plain_film(kR, kL, kC, kEta);
  s.profile = profile;
  return s;
}

ProfileSpec three_lobe(ProfileSurface surface) { return ProfileSpec{3, 0.25, 0.3, surface}; }

FilmKinematics moving_state() {
  FilmKinematics k;
  k.eccentricity = {0.35 * kC, -0.2 * kC};
  k.eccentricity_rate = {0.02, -0.05};  // m/s, comparable to e omega
  k.omega_inner = 1500.0;
  k.omega_outer = 200.0;
  k.angle_inner = 0.8;
  k.angle_outer = -1.9;
  return k;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The inertialess film carries no net torque: M_inner + M_outer + (e x F_inner)_x = 0 (the
// pressure force on the journal acts through its centre, at e from the bore centre).
TEST(ShortFilm, TorqueBalance) {
  for (auto profile : {std::optional<ProfileSpec>{}, std::optional(three_lobe(ProfileSurface::kBore)),
                       std::optional(three_lobe(ProfileSurface::kJournal))}) {
    const ShortFilm film(spec(profile));
    auto ws = film.make_workspace();
    const FilmKinematics k = moving_state();
    const FilmLoads l = film.compute(k, *ws);
    const double scale = std::abs(l.torque_on_inner) + std::abs(l.torque_on_outer);
    EXPECT_NEAR(l.torque_on_inner + l.torque_on_outer + cross(k.eccentricity, l.force_on_inner),
                0.0, 1e-10 * scale);
  }
}

// Eq. (3) is invariant under a change to a frame rotating at w_f: every surface speed drops
// by w_f and the eccentricity acquires the velocity -w_f x e. Viewed from the lobed bore
// (rotating at omega_outer), the same film has a stationary bore and a whirling journal;
// its loads, rotated back, must be the same.
TEST(ShortFilm, RotatingFrameInvariance) {
  for (ProfileSurface surface : {ProfileSurface::kBore, ProfileSurface::kJournal}) {
    const ShortFilm film(spec(three_lobe(surface)));
    auto ws = film.make_workspace();
    const FilmKinematics a = moving_state();
    const double wf = a.omega_outer, theta = 0.7;  // frame speed and its current angle
    const Eigen::Rotation2Dd back(-theta);
    FilmKinematics b;
    b.eccentricity = back * a.eccentricity;
    const Eigen::Vector2d v_rel = a.eccentricity_rate - wf * Eigen::Vector2d(-a.eccentricity.y(),
                                                                               a.eccentricity.x());
    b.eccentricity_rate = back * v_rel;
    b.omega_inner = a.omega_inner - wf;
    b.omega_outer = a.omega_outer - wf;
    b.angle_inner = a.angle_inner - theta;
    b.angle_outer = a.angle_outer - theta;
    const FilmLoads la = film.compute(a, *ws), lb = film.compute(b, *ws);
    const Eigen::Vector2d fa = back * la.force_on_inner;
    EXPECT_NEAR((fa - lb.force_on_inner).norm(), 0.0, 1e-10 * fa.norm());
    EXPECT_NEAR(la.max_pressure, lb.max_pressure, 1e-9 * la.max_pressure);
    // The pressure terms and the Couette term (which depends on omega_a - omega_i only)
    // are frame-invariant.
    EXPECT_NEAR(la.torque_on_inner, lb.torque_on_inner, 1e-10 * std::abs(la.torque_on_inner));
    EXPECT_NEAR(la.torque_on_outer, lb.torque_on_outer, 1e-10 * std::abs(la.torque_on_outer));
  }
}

// A profile carried by the journal spinning at w in a still bore makes the same h(phi, t)
// and the same Omega as that profile carried by a bore spinning at w around a still
// journal: same pressure, same force (only the Couette torque changes sign).
TEST(ShortFilm, JournalProfileEqualsBoreProfileWithSwappedSpeeds) {
  const ShortFilm on_journal(spec(three_lobe(ProfileSurface::kJournal)));
  const ShortFilm on_bore(spec(three_lobe(ProfileSurface::kBore)));
  auto ws = on_journal.make_workspace();
  FilmKinematics a = moving_state();
  a.omega_outer = 0.0;
  FilmKinematics b = a;
  std::swap(b.omega_inner, b.omega_outer);
  std::swap(b.angle_inner, b.angle_outer);
  const FilmLoads la = on_journal.compute(a, *ws), lb = on_bore.compute(b, *ws);
  EXPECT_NEAR((la.force_on_inner - lb.force_on_inner).norm(), 0.0,
              1e-12 * la.force_on_inner.norm());
  EXPECT_DOUBLE_EQ(la.max_pressure, lb.max_pressure);
}

// With both surfaces still, the film only dissipates: the power F . e' it delivers to the
// journal is negative for every velocity, and a radial squeeze is opposed radially.
TEST(ShortFilm, SqueezeOpposesTheMotion) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.eccentricity = {0.3 * kC, 0.0};
  k.eccentricity_rate = {0.01, 0.0};  // toward the bore, thinning the film at phi = 0
  FilmLoads l = film.compute(k, *ws);
  EXPECT_LT(l.force_on_inner.x(), 0.0);
  EXPECT_NEAR(l.force_on_inner.y(), 0.0, 1e-12 * std::abs(l.force_on_inner.x()));
  k.eccentricity_rate = {-0.01, 0.0};
  EXPECT_GT(film.compute(k, *ws).force_on_inner.x(), 0.0);
  for (double angle = 0.0; angle < 2 * kPi; angle += 0.4) {
    k.eccentricity_rate = 0.01 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    EXPECT_LT(film.compute(k, *ws).force_on_inner.dot(k.eccentricity_rate), 0.0) << angle;
  }
}

// The closed form of a circular film (short_film.cc: Sommerfeld's substitution, the
// half-circle pi-film, the peak by Newton's method) against the quadrature of the same
// mid-plane pressure (integrate_active_film: sampled roots, composite Gauss-Legendre, golden-
// section peak), which shares nothing with it but the load assembly. Grid: eps 0.01..0.95,
// attitudes all round, radial and tangential squeeze of both signs up to twice the wedge
// velocity, and surface speeds with a still, a co-rotating, a counter-rotating and a
// rotating bore around a still journal. Tolerance: pi_film.h bounds the quadrature's error
// by 1e-10 relative (the closed form is exact up to rounding); 1e-9 is ten times that (the
// largest differences measured on this grid are 3e-12).
TEST(ShortFilm, CircularClosedFormEqualsQuadrature) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  constexpr double kTolerance = 1e-9;
  const double speeds[][2] = {{1500.0, 0.0}, {1500.0, 400.0}, {1200.0, -300.0}, {0.0, 900.0}};
  // Squeeze velocities in units of max(eps, 0.1) c 1500/s (wedge velocity eps c omega ~ 1).
  const double rates[] = {-2.0, -0.3, 0.0, 0.04, 0.7};
  int checked = 0;
  for (double eps : {0.01, 0.1, 0.3, 0.5, 0.7, 0.85, 0.95}) {
    for (double attitude : {-2.6, -0.4, 0.9, 2.2}) {
      for (const auto& speed : speeds) {
        for (double radial : rates) {
          for (double tangential : rates) {
            FilmKinematics k;
            const Eigen::Vector2d u(std::cos(attitude), std::sin(attitude));
            const Eigen::Vector2d t(-u.y(), u.x());
            k.eccentricity = eps * kC * u;
            const double v = std::max(eps, 0.1) * kC * 1500.0;
            k.eccentricity_rate = v * (radial * u + tangential * t);
            k.omega_inner = speed[0];
            k.omega_outer = speed[1];
            k.angle_outer = 0.4;  // irrelevant to a circular film
            const FilmLoads exact = film.compute(k, *ws), quad = film.quadrature_loads(k);
            const std::string where = ::testing::PrintToString(
                std::vector<double>{eps, attitude, speed[0], speed[1], radial, tangential});
            const double f = quad.force_on_inner.norm();
            EXPECT_LT((exact.force_on_inner - quad.force_on_inner).norm(), kTolerance * f)
                << where;
            EXPECT_NEAR(exact.max_pressure, quad.max_pressure, kTolerance * quad.max_pressure)
                << where;
            // The sum of the torques is twice the pressure term of eq. (9): the Couette terms
            // (exact 2 pi / sqrt(c^2 - e^2) on both paths) cancel.
            const double pressure_torque = quad.torque_on_inner + quad.torque_on_outer;
            EXPECT_NEAR(exact.torque_on_inner + exact.torque_on_outer, pressure_torque,
                        kTolerance * std::abs(pressure_torque) + 1e-15 * f * kC)
                << where;
            EXPECT_NEAR(exact.torque_on_inner, quad.torque_on_inner,
                        kTolerance * std::abs(quad.torque_on_inner))
                << where;
            EXPECT_EQ(exact.min_thickness, quad.min_thickness);
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 7 * 4 * 4 * 5 * 5);
}

// A still journal centred in a still bore carries no pressure: the closed form must not
// divide by the zero it is given.
TEST(ShortFilm, CentredStillFilmHasNoLoad) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  const FilmLoads l = film.compute(FilmKinematics{}, *ws);
  EXPECT_EQ(l.force_on_inner, Eigen::Vector2d::Zero());
  EXPECT_EQ(l.max_pressure, 0.0);
  EXPECT_EQ(l.torque_on_inner, 0.0);
}

// Pure squeeze of the centred journal: p = (3 eta L^2 / (2 c^3)) e' . n(phi) on the half
// where the film thins, so F = -(2 L R / 3)(3 eta L^2 / (2 c^3)) int cos^2 over a half circle
// = -pi eta R L^3 e' / (2 c^3) (Childs 1993, Ch. 3, eps = 0), along -e'.
TEST(ShortFilm, SqueezeOfTheCentredJournal) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.eccentricity_rate = {0.006, -0.008};
  const FilmLoads l = film.compute(k, *ws);
  const Eigen::Vector2d expected =
      -kPi * kEta * kR * std::pow(kL, 3) / (2 * std::pow(kC, 3)) * k.eccentricity_rate;
  EXPECT_LT((l.force_on_inner - expected).norm(), 1e-12 * expected.norm());
  EXPECT_NEAR(l.max_pressure, 3 * kEta * kL * kL * 0.01 / (2 * std::pow(kC, 3)),
              1e-12 * l.max_pressure);
}

// A journal retreating from the wall in a still bore: p = (3 eta L^2 / (4 c^3)) 2 |e_r'|
// cos(theta) / (1 + eps cos theta)^3 on the thick side (theta from the thickest film), whose
// maximum in cos(theta) in (0, 1] lies at cos(theta) = 1 / (2 eps) for eps > 1/2 (two peaks,
// off the line of centres), else at theta = 0. Both peaks of the first case have the same
// value; 1e-12 is rounding (Newton converges to ~1e-14).
TEST(ShortFilm, PeakOfARetreatingJournal) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  const double speed = 0.004;  // m/s, toward the centre
  for (double eps : {0.3, 0.5, 0.8, 0.95}) {
    FilmKinematics k;
    k.eccentricity = eps * kC * Eigen::Vector2d(0.6, -0.8);
    k.eccentricity_rate = -speed * Eigen::Vector2d(0.6, -0.8);
    const double cos_peak = std::min(1.0, 1.0 / (2.0 * eps));
    const double peak = 3 * kEta * kL * kL / (4 * std::pow(kC, 3)) * 2 * speed * cos_peak /
                        std::pow(1 + eps * cos_peak, 3);
    EXPECT_NEAR(film.compute(k, *ws).max_pressure, peak, 1e-12 * peak) << eps;
  }
}

// Ocvirk's steady mid-plane pressure p = (3 eta omega eps L^2 / (4 c^2)) sin(theta) /
// (1 + eps cos(theta))^3, theta from the thickest film, peaks where cos(theta) =
// (1 - sqrt(1 + 24 eps^2)) / (4 eps) (Hamrock et al. 2004, Ch. 10). The peak search
// refines to ~1e-12 rad in phi, where dp/dphi = 0: 1e-9 is rounding.
TEST(ShortFilm, PeakPressureOfOcvirk) {
  FilmSpec s = spec();
  s.ambient_pressure = 1e5;
  const ShortFilm film(s);
  auto ws = film.make_workspace();
  const double omega = 1000.0;
  for (double eps : {0.2, 0.5, 0.8}) {
    FilmKinematics k;
    k.eccentricity = {0.0, -eps * kC};
    k.omega_inner = omega;
    const double cos_t = (1 - std::sqrt(1 + 24 * eps * eps)) / (4 * eps);
    const double sin_t = std::sqrt(1 - cos_t * cos_t);
    const double peak = 3 * kEta * omega * eps * kL * kL / (4 * kC * kC) * sin_t /
                        std::pow(1 + eps * cos_t, 3);
    EXPECT_NEAR(film.compute(k, *ws).max_pressure - s.ambient_pressure, peak, 1e-9 * peak);
  }
}

TEST(ShortFilm, AmbientPressureShiftsPeakOnly) {
  FilmSpec s = spec();
  const ShortFilm gauge(s);
  s.ambient_pressure = 2e5;
  const ShortFilm absolute(s);
  auto ws = gauge.make_workspace();
  const FilmKinematics k = moving_state();
  const FilmLoads a = gauge.compute(k, *ws), b = absolute.compute(k, *ws);
  EXPECT_EQ(a.force_on_inner, b.force_on_inner);
  EXPECT_DOUBLE_EQ(b.max_pressure, a.max_pressure + 2e5);
}

TEST(ShortFilm, ZeroAmplitudeProfileIsCircular) {
  ProfileSpec flat = three_lobe(ProfileSurface::kBore);
  flat.amplitude = 0.0;
  const ShortFilm circular(spec()), lobed(spec(flat));
  auto ws = circular.make_workspace();
  const FilmKinematics k = moving_state();
  EXPECT_EQ(circular.compute(k, *ws).force_on_inner, lobed.compute(k, *ws).force_on_inner);
}

TEST(ShortFilm, ClosedFilmThrows) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.eccentricity = {kC, 0.0};
  k.omega_inner = 100.0;
  EXPECT_THROW(film.compute(k, *ws), FilmClosedError);
  k.eccentricity = {0.8 * kC, 0.8 * kC};
  EXPECT_THROW(film.compute(k, *ws), FilmClosedError);
}

TEST(ShortFilm, RejectsWhatItCannotModel) {
  FilmSpec s = spec();
  s.supply.push_back(SupplyZoneSpec{-0.5, 0.5, -1e-3, 1e-3, 3e5});
  EXPECT_THROW(ShortFilm{s}, std::invalid_argument);
  s = spec();
  s.cavitation = CavitationKind::kSmooth;
  EXPECT_THROW(ShortFilm{s}, std::invalid_argument);
  s = spec();
  s.cavitation = CavitationKind::kReynolds;
  EXPECT_NO_THROW(ShortFilm{s});
  s = spec();
  s.ambient_pressure = 0.0;
  s.cavitation_pressure = 1e4;
  EXPECT_THROW(ShortFilm{s}, std::invalid_argument);
}

}  // namespace
}  // namespace whirl
