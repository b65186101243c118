// analyze_bearing: option checks, continuation over speeds, lobed films, and failures that
// are recorded per speed (the closed-form validation is in tests/validation/film_short_*).
#include "stability/bearing_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "film/short_film.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

// The paper's Laval rotor bearing (Sec. 3.1): r_S, l_B, Psi, eta.
FilmSpec spec() { return test::laval_film(); }

BearingAnalysisOptions options() {
  BearingAnalysisOptions o;
  o.speeds_hz = {50.0, 100.0, 200.0, 400.0, 800.0};
  o.load = 0.5 * 2.5 * 9.81;  // half the disk weight per bearing
  return o;
}

TEST(BearingAnalysis, RejectsBadOptions) {
  const ShortFilm film(spec());
  BearingAnalysisOptions o = options();
  o.speeds_hz = {};
  EXPECT_THROW(analyze_bearing(film, o), std::invalid_argument);
  o = options();
  o.speeds_hz = {100.0, 0.0};
  EXPECT_THROW(analyze_bearing(film, o), std::invalid_argument);
  o = options();
  o.load = -1.0;
  EXPECT_THROW(analyze_bearing(film, o), std::invalid_argument);
  o = options();
  o.load_direction = Eigen::Vector2d::Zero();
  EXPECT_THROW(analyze_bearing(film, o), std::invalid_argument);
  o = options();
  o.step_fraction = 0.0;
  EXPECT_THROW(analyze_bearing(film, o), std::invalid_argument);
}

// Higher speed, lighter relative load: eccentricity falls and the Sommerfeld number grows
// in proportion to the speed; every speed balances the load.
TEST(BearingAnalysis, SpeedSweepOfCircularFilm) {
  const ShortFilm film(spec());
  const BearingAnalysisOptions o = options();
  const BearingAnalysisResult r = analyze_bearing(film, o);
  ASSERT_TRUE(r.all_converged());
  auto ws = film.make_workspace();
  for (size_t i = 0; i < r.points.size(); ++i) {
    const BearingPoint& p = r.points[i];
    FilmKinematics k;
    k.eccentricity = p.eccentricity;
    k.omega_inner = 2 * M_PI * p.speed_hz;
    const Eigen::Vector2d f = film.compute(k, *ws).force_on_inner;
    EXPECT_NEAR((f + o.load * o.load_direction).norm(), 0.0, 1e-9 * o.load);
    EXPECT_LT(p.friction_torque_nm, 0.0);
    EXPECT_GT(p.max_pressure_pa, 0.0);
    EXPECT_NEAR(p.min_thickness_m, spec().clearance * (1 - p.eccentricity_ratio), 1e-15);
    if (i > 0) {
      EXPECT_LT(p.eccentricity_ratio, r.points[i - 1].eccentricity_ratio);
      EXPECT_NEAR(p.sommerfeld_number / r.points[i - 1].sommerfeld_number,
                  p.speed_hz / r.points[i - 1].speed_hz, 1e-12);
    }
  }
}

// A 3-lobe bore (the paper's Sec. 3.1 bearing with a lobed bore): the equilibrium exists at
// every speed, and the coefficients agree with differences over a 10x larger step (the
// truncation error of the default step is then ~1 % of the difference between the two).
TEST(BearingAnalysis, LobedFilmEquilibriumAndCoefficients) {
  FilmSpec s = spec();
  s.profile = ProfileSpec{3, 0.3, 0.0, ProfileSurface::kBore};
  const ShortFilm film(s);
  BearingAnalysisOptions o = options();
  const BearingAnalysisResult r = analyze_bearing(film, o);
  ASSERT_TRUE(r.all_converged()) << r.points[0].message;
  o.step_fraction = 1e-2;
  const BearingAnalysisResult coarse = analyze_bearing(film, o);
  for (size_t i = 0; i < r.points.size(); ++i) {
    const BearingPoint &a = r.points[i], &b = coarse.points[i];
    EXPECT_LT((a.stiffness - b.stiffness).norm(), 1e-3 * a.stiffness.norm()) << a.speed_hz;
    EXPECT_LT((a.damping - b.damping).norm(), 1e-3 * a.damping.norm()) << a.speed_hz;
  }
}

// A lobed film closes before eps = 1 (at 1 - amplitude along a lobe): overload there is a
// recorded failure, not a FilmClosedError escaping the analysis.
TEST(BearingAnalysis, OverloadedLobedFilmFailsPerSpeed) {
  FilmSpec s = spec();
  s.profile = ProfileSpec{3, 0.4, 0.0, ProfileSurface::kBore};
  const ShortFilm film(s);
  BearingAnalysisOptions o = options();
  o.load = 5e4;
  o.speeds_hz = {10.0};
  BearingAnalysisResult r;
  ASSERT_NO_THROW(r = analyze_bearing(film, o));
  EXPECT_NE(r.points[0].status, BearingPointStatus::kConverged);
  EXPECT_NE(r.points[0].message.find("speed 10 Hz"), std::string::npos) << r.points[0].message;
}

}  // namespace
}  // namespace whirl
