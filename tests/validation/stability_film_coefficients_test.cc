// Validation: the finite-difference film coefficients inside the assembled linear system
// (Bearing::coefficients scattered by linearize(), stability/linearize.cc, about the model's
// equilibrium, stability/equilibrium.cc) equal those `whirl bearing` reports for the same film
// state (analyze_bearing / film_coefficients, stability/bearing_analysis.cc). The two paths
// share only the film model: different equilibrium solvers (whole model vs. single film),
// different step rules (1e-4 c_min vs. 1e-3 of the local gap) and different scatter.
//
// Tolerances (relative, Frobenius norm of the 2 x 2 blocks), from the step rules:
// - closed-form short film: the paths differ by the truncation of `whirl bearing`'s larger
//   step (1e-3 of the gap against 1e-4 c), ~C step^2 with C growing like 1/eps at small
//   eccentricity, where the pi-film cut makes the force ~|e| e (third derivative ~1/|e|):
//   ~(1e-3)^2 / 0.017 ~ 6e-5 at the smallest eps here (observed 2.5e-5): 1e-4. That this is
//   truncation and nothing else is checked by refining `whirl bearing`'s step to 1e-4: the
//   difference must fall ~100 x, to the truncation of both paths at h = 1e-4 (observed
//   <= 3.7e-7): 1e-6.
// - Reynolds film: the pressure solve stops at a change of 1e-8 of the peak pressure per sweep
//   (ReynoldsOptions::tolerance), so each force carries ~1e-8 of noise (times the peak-to-mean
//   pressure ratio, a few), which the step of 1e-4 c turns into a few 1e-4 of the coefficients
//   (observed <= 3.4e-4): 1e-3. A smaller step does not help here (noise / step grows).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "film/film_model.h"
#include "stability/bearing_analysis.h"
#include "stability/linearize.h"
#include "stability/operating_point.h"
#include "support/film_spec.h"
#include "support/journal_case.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kGravity = 9.81;

// The Laval film of paper App. A.1 (r = 9 mm, L = 10 mm, psi = 3.58e-3, eta = 6.4 mPa s).
FilmSpec laval_film(FilmModelKind model) {
  FilmSpec f = test::laval_film(model);
  f.cavitation = model == FilmModelKind::kReynolds ? CavitationKind::kSmooth : CavitationKind::kGumbel;
  return f;
}

Eigen::Matrix2d block(const Eigen::SparseMatrix<double>& a, int row, int col) {
  return Eigen::MatrixXd(a).block<2, 2>(row, col);
}

double relative_difference(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) {
  return (a - b).norm() / b.norm();
}

struct Case {
  FilmModelKind model;
  double tolerance;          // at `whirl bearing`'s default step
  double refined_tolerance;  // with its step refined to 1e-4 (0: not checked)
};

constexpr double kRefinedStep = 1e-4;

class AssembledJournalCoefficients : public ::testing::TestWithParam<Case> {};

TEST_P(AssembledJournalCoefficients, EqualWhirlBearingAtTheSameEquilibrium) {
  // Half the Laval disk on one journal: load 12.26 N; eps from ~0.8 (50 Hz) to ~0.2 (800 Hz).
  const double mass = 1.25, load = mass * kGravity;
  BearingSpec b;
  b.name = "journal";
  b.kind = BearingKind::kJournal;
  b.film = laval_film(GetParam().model);
  const Model model = build_model(test::journal_in_bearing(mass, b, kGravity));
  const std::unique_ptr<FilmModel> film = make_film_model(b.film);
  const double tol = GetParam().tolerance;
  for (double speed_hz : {50.0, 150.0, 400.0, 800.0}) {
    SCOPED_TRACE(::testing::Message() << speed_hz << " Hz");
    BearingAnalysisOptions o;
    o.speeds_hz = {speed_hz};
    o.load = load;
    const BearingAnalysisResult bearing = analyze_bearing(*film, o);
    ASSERT_TRUE(bearing.all_converged()) << bearing.points[0].message;
    const BearingPoint& p = bearing.points[0];

    ModelWorkspace ws = model.make_workspace();
    const ModelState state = equilibrium_state(model, speed_hz, ws);
    // Same film state: both equilibria balance the same load on the same film.
    EXPECT_LT((state.q.head<2>() - p.eccentricity).norm(), tol * b.film.clearance);
    const LinearSystem s = linearize(model, state, ws);
    // One lumped node without springs: the whole stiffness and damping are the film's.
    EXPECT_LT(relative_difference(block(s.stiffness, 0, 0), p.stiffness), tol);
    EXPECT_LT(relative_difference(block(s.damping, 0, 0), p.damping), tol);
    if (GetParam().refined_tolerance > 0.0) {
      o.step_fraction = kRefinedStep;
      const BearingPoint fine = analyze_bearing(*film, o).points[0];
      EXPECT_LT(relative_difference(block(s.stiffness, 0, 0), fine.stiffness), GetParam().refined_tolerance);
      EXPECT_LT(relative_difference(block(s.damping, 0, 0), fine.damping), GetParam().refined_tolerance);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FilmModels, AssembledJournalCoefficients,
                         ::testing::Values(Case{FilmModelKind::kShort, 1e-4, 1e-6},
                                           Case{FilmModelKind::kReynolds, 1e-3, 0.0}),
                         [](const auto& info) {
                           return info.param.model == FilmModelKind::kShort ? "short" : "reynolds";
                         });

TEST(AssembledFloatingRingCoefficients, EqualEachFilmsCoefficientsAtTheRingEquilibrium) {
  // A journal in a floating ring (short films, turbocharger-like sizes): the assembled blocks
  // are K_jj = K_i, K_jr = K_rj = -K_i, K_rr = K_i + K_o (the inner film acts on the shaft
  // with e = x_j - x_r and on the ring with the opposite force), likewise C, with each film's
  // coefficients by film_coefficients() at its own kinematic state (bearing_analysis.h).
  BearingSpec b;
  b.name = "ring";
  b.kind = BearingKind::kFloatingRing;
  b.inner = laval_film(FilmModelKind::kShort);
  b.inner.radius = 3.75e-3;
  b.inner.length = 5e-3;
  b.inner.clearance = 15e-6;
  b.outer = b.inner;
  b.outer.radius = 6.5e-3;
  b.outer.length = 6e-3;
  b.outer.clearance = 40e-6;
  b.ring_mass = 5e-3;
  const Model model = build_model(test::journal_in_bearing(0.3, b, kGravity));
  const std::unique_ptr<FilmModel> inner = make_film_model(b.inner), outer = make_film_model(b.outer);
  const std::unique_ptr<FilmWorkspace> wi = inner->make_workspace(), wo = outer->make_workspace();
  for (double speed_hz : {500.0, 2000.0}) {
    SCOPED_TRACE(::testing::Message() << speed_hz << " Hz");
    ModelWorkspace ws = model.make_workspace();
    const ModelState state = equilibrium_state(model, speed_hz, ws);
    const LinearSystem s = linearize(model, state, ws);
    const int j = 0, r = model.rotor.num_dofs;  // journal y, then the ring's y
    FilmKinematics ki, ko;
    ki.eccentricity = state.q.segment<2>(j) - state.q.segment<2>(r);
    ki.omega_inner = kTwoPi * speed_hz;
    ki.omega_outer = state.ring_speed(0);
    ko.eccentricity = state.q.segment<2>(r);
    ko.omega_inner = state.ring_speed(0);
    // Tolerances as the short journal film above, at the default and the refined step.
    for (const auto& [step, tol] : {std::pair{BearingAnalysisOptions{}.step_fraction, 1e-4},
                                    std::pair{kRefinedStep, 1e-6}}) {
      SCOPED_TRACE(::testing::Message() << "step " << step);
      const FilmCoefficients ci = film_coefficients(*inner, *wi, ki, step);
      const FilmCoefficients co = film_coefficients(*outer, *wo, ko, step);
      EXPECT_LT(relative_difference(block(s.stiffness, j, j), ci.stiffness), tol);
      EXPECT_LT(relative_difference(block(s.damping, j, j), ci.damping), tol);
      EXPECT_LT(relative_difference(-block(s.stiffness, j, r), ci.stiffness), tol);
      EXPECT_LT(relative_difference(-block(s.stiffness, r, j), ci.stiffness), tol);
      EXPECT_LT(relative_difference(block(s.stiffness, r, r), ci.stiffness + co.stiffness), tol);
      EXPECT_LT(relative_difference(block(s.damping, r, r), ci.damping + co.damping), tol);
    }
  }
}

// A lobed film stays open at |e| = c_nom (here its thinnest film is ~0.11 c_nom): the step
// follows the thinnest film, not c_nom - |e|, so the coefficients are finite there and
// continuous across it (the step had gone to 0 and kzz changed sign, an independent check's
// `whirl bearing` on laval_3lobe.toml near eps 1). Closed-form short film: truncation only.
TEST(LobedFilmCoefficients, ContinuousAcrossTheNominalClearance) {
  FilmSpec spec = laval_film(FilmModelKind::kShort);
  spec.profile = ProfileSpec{3, 0.25, 0.3, ProfileSurface::kBore};
  const std::unique_ptr<FilmModel> film = make_film_model(spec);
  const std::unique_ptr<FilmWorkspace> ws = film->make_workspace();
  const auto at = [&](double eps) {
    FilmKinematics k;
    k.eccentricity = eps * spec.clearance * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
    k.omega_inner = 600.0;
    return film_coefficients(*film, *ws, k, 1e-3);
  };
  const FilmCoefficients below = at(1.0 - 1e-6), on = at(1.0), above = at(1.0 + 1e-6);
  ASSERT_TRUE(on.stiffness.allFinite() && on.damping.allFinite());
  EXPECT_LT(relative_difference(below.stiffness, on.stiffness), 1e-4);
  EXPECT_LT(relative_difference(above.stiffness, on.stiffness), 1e-4);
  EXPECT_LT(relative_difference(below.damping, on.damping), 1e-4);
  EXPECT_LT(relative_difference(above.damping, on.damping), 1e-4);
}

}  // namespace
}  // namespace whirl
