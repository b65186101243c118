// The model equilibrium (stability/equilibrium.h) against the single-film analysis
// (stability/bearing_analysis.h) on the Laval case, whose massless journals each carry half
// the disk's weight: two solvers, one shared load continuation, different unknowns (rotor
// positions against the journal's e / c). And the turbocharger's floating rings from rest at
// a low speed, where Newton without a trust region stalled (issue 16).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "film/film_model.h"
#include "io/case_reader.h"
#include "stability/bearing_analysis.h"
#include "stability/equilibrium.h"
#include "stability/operating_point.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

CaseSpec laval(CavitationKind law) {
  CaseSpec spec = read_case(WHIRL_SOURCE_DIR "/cases/laval_circular.toml");
  for (BearingSpec& b : spec.bearings) b.film.cavitation = law;
  return spec;
}

TEST(ModelEquilibrium, LavalJournalsMatchTheSingleFilmAnalysisForEveryLaw) {
  for (CavitationKind law : {CavitationKind::kSmooth, CavitationKind::kReynolds, CavitationKind::kGumbel}) {
    const CaseSpec spec = laval(law);
    const Model model = build_model(spec);
    const FilmSpec& film_spec = spec.bearings[0].film;
    const std::unique_ptr<FilmModel> film = make_film_model(film_spec);
    BearingAnalysisOptions o;
    o.speeds_hz = {50, 100, 200, 400, 800};
    o.load = 2.5 * 9.81 / 2.0;  // the disk's weight on each journal
    o.coefficients = false;
    const BearingAnalysisResult single = analyze_bearing(*film, o);
    for (size_t i = 0; i < o.speeds_hz.size(); ++i) {
      SCOPED_TRACE(::testing::Message() << "law " << static_cast<int>(law) << ", "
                                        << o.speeds_hz[i] << " Hz");
      ModelWorkspace ws = model.make_workspace();
      const EquilibriumResult eq = solve_equilibrium(model, kTwoPi * o.speeds_hz[i], ws);
      ASSERT_TRUE(eq.converged) << eq.message;
      ASSERT_EQ(single.points[i].status, BearingPointStatus::kConverged) << single.points[i].message;
      const std::vector<int>& dofs = model.bearings[0].dofs;
      const Eigen::Vector2d e(eq.state.q(dofs[0]), eq.state.q(dofs[1]));
      // Both accept at the film's accuracy (~1e-8 of the load): e agrees far below 1e-5 c.
      EXPECT_LT((e - single.points[i].eccentricity).norm(), 1e-5 * film_spec.clearance);
    }
  }
}

TEST(ModelEquilibrium, TurbochargerRingsFromRestAtLowSpeedForEveryLaw) {
  // 50 Hz from rest: the outer films run at |e|/c ~0.97 (supply pressure and weight against
  // rings turning at 7-8 % of the shaft speed); Newton from the concentric start did not
  // converge in 60 iterations (4e-4 of its force scale) before the trust region, and with
  // the Gumbel law needs 66 in it. The warm-started path down from 100 Hz must reach the
  // same equilibrium.
  for (CavitationKind law : {CavitationKind::kSmooth, CavitationKind::kReynolds, CavitationKind::kGumbel}) {
    SCOPED_TRACE(::testing::Message() << "law " << static_cast<int>(law));
    CaseSpec spec = read_case(WHIRL_SOURCE_DIR "/cases/turbocharger_frb_circular.toml");
    for (BearingSpec& b : spec.bearings) b.inner.cavitation = b.outer.cavitation = law;
    const Model model = build_model(spec);
    ModelWorkspace ws = model.make_workspace();
    const EquilibriumResult rest = solve_equilibrium(model, kTwoPi * 50.0, ws);
    ASSERT_TRUE(rest.converged) << rest.message;
    RecordProperty("newton_iterations_from_rest_law_" + std::to_string(static_cast<int>(law)),
                   rest.iterations);
    EquilibriumLinearizer warm(model);
    for (double speed_hz : {100.0, 80.0, 65.0}) warm.equilibrium(speed_hz);
    const ModelState down = warm.equilibrium(50.0);
    EXPECT_EQ(warm.starts().fallbacks, 0);
    double c_min = 1.0;
    for (const BearingPlacement& p : model.bearings)
      for (double c : p.bearing->clearances()) c_min = std::min(c_min, c);
    EXPECT_LT((rest.state.q - down.q).cwiseAbs().maxCoeff(), 1e-5 * c_min);
    for (int r = 0; r < model.num_rings; ++r) {
      EXPECT_GT(rest.state.ring_speed(r), 0.0);
      EXPECT_LT(rest.state.ring_speed(r), kTwoPi * 50.0);
      EXPECT_NEAR(rest.state.ring_speed(r), down.ring_speed(r), 1e-6 * kTwoPi * 50.0);
    }
  }
}

}  // namespace
}  // namespace whirl
