// LongFilm: its pressure solves the long-bearing limit of eq. (3) for moving states, and
// its loads obey the torque balance and rotating-frame invariance; specs it rejects.
#include "film/long_film.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "film/film_geometry.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.02, kL = 0.05, kC = 50e-6, kEta = 0.01;

FilmSpec spec() { return test::plain_film(kR, kL, kC, kEta, FilmModelKind::kLong); }

FilmKinematics moving_state() {
  FilmKinematics k;
  k.eccentricity = {0.45 * kC, -0.3 * kC};
  k.eccentricity_rate = {0.02, -0.05};
  k.omega_inner = 1500.0;
  k.omega_outer = 200.0;
  return k;
}

// (1/R^2) d/dphi(h^3 dp/dphi) = 6 eta (Omega dh/dphi + 2 dh/dt), checked by nested central
// differences (step 1e-3: truncation ~1e-7 of the source's scale), periodicity, and
// p = 0 at the thickest film.
TEST(LongFilm, PressureSolvesTheLongBearingEquation) {
  const LongFilm film(spec());
  const FilmGeometry g(spec());
  for (double scale : {0.0, 0.3, 1.0, 1.8}) {
    FilmKinematics k = moving_state();
    k.eccentricity *= scale;
    auto flux = [&](double phi) {
      const double d = 1e-4;
      const double h = g.thickness(phi, k);
      return h * h * h * (film.pressure(phi + d, k) - film.pressure(phi - d, k)) / (2 * d);
    };
    const double source_scale = 6 * kEta * (2000.0 * kC + 2 * 0.05);
    for (double phi = -3.0; phi < 3.2; phi += 0.5) {
      const double d = 1e-3;
      const double lhs = (flux(phi + d) - flux(phi - d)) / (2 * d) / (kR * kR);
      const double rhs = 6 * kEta *
                         (FilmGeometry::wedge_speed(k) * g.thickness_slope(phi, k) +
                          2 * g.thickness_rate(phi, k));
      EXPECT_NEAR(lhs, rhs, 1e-5 * source_scale) << "phi " << phi << " scale " << scale;
      EXPECT_NEAR(film.pressure(phi, k), film.pressure(phi + 2 * kPi, k),
                  1e-9 * std::abs(film.pressure(phi, k)) + 1e-6);
    }
    if (scale > 0.0) {
      const double thickest = std::atan2(-k.eccentricity.y(), -k.eccentricity.x());
      EXPECT_NEAR(film.pressure(thickest, k), 0.0, 1e-6);
    }
  }
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

TEST(LongFilm, TorqueBalance) {
  const LongFilm film(spec());
  auto ws = film.make_workspace();
  const FilmKinematics k = moving_state();
  const FilmLoads l = film.compute(k, *ws);
  const double scale = std::abs(l.torque_on_inner) + std::abs(l.torque_on_outer);
  EXPECT_NEAR(l.torque_on_inner + l.torque_on_outer + cross(k.eccentricity, l.force_on_inner),
              0.0, 1e-10 * scale);
}

// As for the short film: in a frame rotating at w_f all surface speeds drop by w_f and the
// journal acquires the whirl velocity -w_f x e; the film cannot tell.
TEST(LongFilm, RotatingFrameInvariance) {
  const LongFilm film(spec());
  auto ws = film.make_workspace();
  const FilmKinematics a = moving_state();
  for (double wf : {a.omega_outer, 0.5 * a.omega_inner, -300.0}) {
    const double theta = -1.3;
    const Eigen::Rotation2Dd back(-theta);
    FilmKinematics b;
    b.eccentricity = back * a.eccentricity;
    b.eccentricity_rate =
        back * (a.eccentricity_rate - wf * Eigen::Vector2d(-a.eccentricity.y(), a.eccentricity.x()));
    b.omega_inner = a.omega_inner - wf;
    b.omega_outer = a.omega_outer - wf;
    const FilmLoads la = film.compute(a, *ws), lb = film.compute(b, *ws);
    const Eigen::Vector2d fa = back * la.force_on_inner;
    EXPECT_NEAR((fa - lb.force_on_inner).norm(), 0.0, 1e-10 * fa.norm()) << wf;
    EXPECT_NEAR(la.torque_on_inner, lb.torque_on_inner, 1e-10 * std::abs(la.torque_on_inner));
  }
}

TEST(LongFilm, ClosedFilmThrows) {
  const LongFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.eccentricity = {0.0, -1.0001 * kC};
  EXPECT_THROW(film.compute(k, *ws), FilmClosedError);
}

TEST(LongFilm, RejectsProfilesAndSupply) {
  FilmSpec s = spec();
  s.profile = ProfileSpec{3, 0.2, 0.0, ProfileSurface::kBore};
  EXPECT_THROW(LongFilm{s}, std::invalid_argument);
  s = spec();
  s.supply.push_back(SupplyZoneSpec{-0.5, 0.5, -1e-3, 1e-3, 3e5});
  EXPECT_THROW(LongFilm{s}, std::invalid_argument);
  s = spec();
  s.cavitation = CavitationKind::kReynolds;
  EXPECT_THROW(LongFilm{s}, std::invalid_argument);
}

}  // namespace
}  // namespace whirl
