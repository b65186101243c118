// analyze_bearing: option checks, continuation over speeds, lobed films, acceptance at the
// Reynolds film's accuracy, and failures that are recorded per speed with the iterate at the
// requested load (the closed-form validation is in tests/validation/film_short_*).
#include "stability/bearing_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "film/reynolds_film.h"
#include "io/case_reader.h"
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

FilmSpec reynolds_spec(CavitationKind law) {
  FilmSpec s = spec();
  s.model = FilmModelKind::kReynolds;
  s.cavitation = law;
  return s;
}

// Swift-Stieber at 48x12: the warm-started film reproduces its force only to ~1e-8, so a
// fixed 1e-10 test failed every speed (issue 16). Accepted at the film's accuracy, the
// equilibrium is that of an exactly solved film (KLU to 1e-13, which reaches 1e-10): the
// eccentricity within 1e-6 of it, far below any reported digit.
TEST(BearingAnalysis, SwiftStieberConvergesAtTheFilmsAccuracy) {
  const FilmSpec s = reynolds_spec(CavitationKind::kReynolds);
  const auto film = make_reynolds_film(s);
  ReynoldsOptions exact_options;
  exact_options.solver = ReynoldsSolverKind::kKlu;
  exact_options.tolerance = 1e-13;
  const auto exact = make_reynolds_film(s, exact_options);
  BearingAnalysisOptions o = options();
  o.coefficients = false;
  const BearingAnalysisResult r = analyze_bearing(*film, o);
  const BearingAnalysisResult e = analyze_bearing(*exact, o);
  for (size_t i = 0; i < r.points.size(); ++i) {
    const BearingPoint &p = r.points[i], &q = e.points[i];
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << p.message;
    ASSERT_EQ(q.status, BearingPointStatus::kConverged) << q.message;
    EXPECT_LE(p.force_residual, 1e-6) << p.speed_hz;
    EXPECT_LE(q.force_residual, 1e-10) << q.speed_hz;
    EXPECT_LT((p.eccentricity - q.eccentricity).norm(), 1e-6 * s.clearance) << p.speed_hz;
  }
}

// A film solved only to 1e-3 cannot resolve its force to the 1e-6 an equilibrium is accepted
// at: a failure that says so, not an equilibrium at its noise.
TEST(BearingAnalysis, LooseFilmIsNotAcceptedAtItsNoise) {
  ReynoldsOptions loose;
  loose.tolerance = 1e-3;
  const auto film = make_reynolds_film(reynolds_spec(CavitationKind::kReynolds), loose);
  BearingAnalysisOptions o = options();
  o.speeds_hz = {100.0};
  const BearingPoint p = analyze_bearing(*film, o).points.front();
  ASSERT_EQ(p.status, BearingPointStatus::kNotConverged);
  EXPECT_GT(p.force_residual, 1e-6) << p.message;
  EXPECT_NE(p.message.find("the film resolves its force only to"), std::string::npos)
      << p.message;
}

// Overload: the message names the requested load and the best iterate at it, not a level of
// the load continuation.
TEST(BearingAnalysis, FailureReportsTheIterateAtTheRequestedLoad) {
  const auto film = make_reynolds_film(reynolds_spec(CavitationKind::kReynolds));
  BearingAnalysisOptions o = options();
  o.speeds_hz = {50.0};
  o.load = 1e6;
  const BearingPoint p = analyze_bearing(*film, o).points.front();
  ASSERT_NE(p.status, BearingPointStatus::kConverged);
  EXPECT_NE(p.message.find("load 1e+06 N: no static equilibrium found"), std::string::npos)
      << p.message;
  EXPECT_NE(p.message.find("best iterate at 1e+06 N"), std::string::npos) << p.message;
  EXPECT_GT(p.force_residual, 1e-6) << p.message;
}

// A 6-lobe ring film (25 % lobes, supplied at 4 bar) at ring speeds too low to lift 0.8 N:
// the journal runs into the lobes, where a difference step of the stiffness crosses the
// closed gap (below c - |e| there). That is a point at the eccentricity limit with its
// reason, not an exception out of analyze_bearing().
TEST(BearingAnalysis, LobedFilmAtTheWallIsALimitPointNotAnException) {
  const CaseSpec spec = read_case(WHIRL_SOURCE_DIR "/cases/turbocharger_frb_6lobe.toml");
  const std::unique_ptr<FilmModel> film = make_film_model(spec.bearings.at(0).outer);
  BearingAnalysisOptions o;
  o.speeds_hz = {10.0, 40.0};
  o.load = 0.8;
  BearingAnalysisResult r;
  ASSERT_NO_THROW(r = analyze_bearing(*film, o));
  for (const BearingPoint& p : r.points) {
    EXPECT_EQ(p.status, BearingPointStatus::kEccentricityLimit) << p.message;
    EXPECT_NE(p.message.find("runs to the wall"), std::string::npos) << p.message;
  }
}

}  // namespace
}  // namespace whirl
