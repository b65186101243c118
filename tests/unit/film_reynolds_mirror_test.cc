// Unit tests of the mirrored Reynolds solve (ReynoldsGrid::mirrored_in_x,
// ReynoldsPsorSolver): which grids are mirror-symmetric about x = 0, and that
// the projected SOR on half the rows gives the full grid's answer (KLU on every
// row, node by node) for even and odd n_x, every cavitation law, a supply zone
// and a lobed bore, in as many sweeps.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "film/film_geometry.h"
#include "film/reynolds_film.h"
#include "film/reynolds_grid.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

FilmSpec film(CavitationKind cav, int n_x) {
  FilmSpec s = test::plain_film(0.01, 0.01, 10e-6, 0.01, FilmModelKind::kReynolds);
  s.cavitation = cav;
  s.n_x = n_x;
  return s;
}

bool mirrored(const FilmSpec& s) {
  const FilmGeometry g(s);
  return ReynoldsGrid(s, g).mirrored_in_x();
}

TEST(FilmReynoldsMirror, GridsMirroredAboutTheMidPlane) {
  for (const int n_x : {2, 11, 12}) {
    FilmSpec s = film(CavitationKind::kReynolds, n_x);
    EXPECT_TRUE(mirrored(s)) << n_x;
    // A zone between the two middle rows (n_x even) or on the middle one (odd),
    // its bounds off the grid lines by rounding only.
    const double dx = s.length / (n_x + 1);
    s.supply = {SupplyZoneSpec{1.0, 1.3, -0.3 * dx, 0.3 * dx, 3e5}};
    EXPECT_TRUE(mirrored(s)) << n_x;
    s.supply[0].x_from = -0.7 * dx;
    EXPECT_FALSE(mirrored(s)) << n_x;
  }
  FilmSpec plain = film(CavitationKind::kReynolds, 12);
  FilmSpec gap = plain;
  gap.phi_grid = PhiGridKind::kGap;
  EXPECT_TRUE(mirrored(gap));
  FilmSpec central = plain;  // a zone at the mid-plane, as the turbocharger's supply
  central.supply = {SupplyZoneSpec{-1.047, 1.047, -0.5e-3, 0.5e-3, 4e5}};
  EXPECT_TRUE(mirrored(central));
  FilmSpec pair = plain;  // two zones, each the other's mirror image
  pair.supply = {SupplyZoneSpec{1.0, 1.3, -3e-3, -1e-3, 3e5},
                 SupplyZoneSpec{1.0, 1.3, 1e-3, 3e-3, 3e5}};
  EXPECT_TRUE(mirrored(pair));
  FilmSpec shifted = plain;
  shifted.supply = {SupplyZoneSpec{1.0, 1.3, -2e-3, 1.3e-3, 3e5}};
  EXPECT_FALSE(mirrored(shifted));
  FilmSpec one_side = plain;
  one_side.supply = {SupplyZoneSpec{1.0, 1.3, 1e-3, 3e-3, 3e5}};
  EXPECT_FALSE(mirrored(one_side));
  FilmSpec other_pressure = pair;
  other_pressure.supply[1].pressure = 2e5;
  EXPECT_FALSE(mirrored(other_pressure));
}

// Both solvers to 1e-10 of the pressure scale (as
// SolverAgreement.PsorMatchesKlu): the loads agree to 1e-7.
TEST(FilmReynoldsMirror, HalfTheRowsGiveTheFullGridsAnswer) {
  for (const int n_x : {2, 3, 11, 12}) {
    for (const CavitationKind cav :
         {CavitationKind::kGumbel, CavitationKind::kReynolds, CavitationKind::kSmooth}) {
      FilmSpec s = film(cav, n_x);
      s.profile = ProfileSpec{3, 0.25, 0.1, ProfileSurface::kBore};
      s.supply = {SupplyZoneSpec{1.0, 1.3, -1.3e-3, 1.3e-3, 3e5}};
      ASSERT_TRUE(mirrored(s));
      auto psor = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor, .tolerance = 1e-10});
      auto klu = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kKlu, .tolerance = 1e-10});
      auto ws_p = psor->make_workspace();
      auto ws_k = klu->make_workspace();
      for (const double eps : {0.3, 0.9}) {
        FilmKinematics k;
        k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(2.5), std::sin(2.5));
        k.eccentricity_rate = Eigen::Vector2d(2e-4, -1e-4);
        k.omega_inner = 1000.0;
        k.omega_outer = 150.0;
        k.angle_outer = 0.4;
        const FilmLoads a = psor->compute(k, *ws_p);
        const FilmLoads b = klu->compute(k, *ws_k);
        ASSERT_FALSE(reynolds_solve_stats(*ws_p).fell_back);
        const std::string where = "n_x " + std::to_string(n_x) + ", law " +
                                  std::to_string(static_cast<int>(cav)) + ", eps " +
                                  std::to_string(eps);
        EXPECT_LT((a.force_on_inner - b.force_on_inner).norm(), 1e-7 * b.force_on_inner.norm())
            << where;
        EXPECT_NEAR(a.torque_on_inner, b.torque_on_inner, 1e-7 * std::abs(b.torque_on_inner))
            << where;
        EXPECT_NEAR(a.max_pressure, b.max_pressure, 1e-7 * b.max_pressure) << where;
        // Node by node: a few solve tolerances of the pressure scale.
        const Eigen::MatrixXd& p = reynolds_pressure(*ws_p);
        const Eigen::MatrixXd& q = reynolds_pressure(*ws_k);
        const double scale = (q.array() - s.ambient_pressure).abs().maxCoeff();
        EXPECT_LT((p - q).cwiseAbs().maxCoeff(), 1e-8 * scale) << where;
      }
    }
  }
}

// The half problem converges as fast as the whole one: a film whose zone is
// shifted by 1e-9 m (not mirrored, the same field to ~1e-7) takes as many
// sweeps, to the check interval (every third sweep), from a cold start and from
// a warm one.
TEST(FilmReynoldsMirror, HalfTheRowsTakeNoMoreSweeps) {
  for (const int n_x : {11, 12}) {
    for (const CavitationKind cav :
         {CavitationKind::kGumbel, CavitationKind::kReynolds, CavitationKind::kSmooth}) {
      FilmSpec s = film(cav, n_x);
      s.supply = {SupplyZoneSpec{1.0, 1.3, -1.3e-3, 1.3e-3, 3e5}};
      FilmSpec shifted = s;
      shifted.supply[0].x_to += 1e-9;
      ASSERT_FALSE(mirrored(shifted));
      int sweeps[2][2];
      for (int m = 0; m < 2; ++m) {
        auto model =
            make_reynolds_film(m == 0 ? s : shifted, {.solver = ReynoldsSolverKind::kPsor});
        auto ws = model->make_workspace();
        FilmKinematics k;
        k.eccentricity = 0.9 * s.clearance * Eigen::Vector2d(std::cos(2.5), std::sin(2.5));
        k.omega_inner = 1000.0;
        model->compute(k, *ws);
        sweeps[m][0] = reynolds_solve_stats(*ws).iterations;
        k.eccentricity *= 1.001;
        model->compute(k, *ws);
        sweeps[m][1] = reynolds_solve_stats(*ws).iterations;
      }
      for (int start = 0; start < 2; ++start) {
        EXPECT_LE(sweeps[0][start], sweeps[1][start] + 3)
            << "n_x " << n_x << ", law " << static_cast<int>(cav) << (start ? ", warm" : ", cold");
      }
    }
  }
}

// The columns of the film's stiffness by central differences (1e-4 c, as
// Bearing::coefficients) at the default tolerance: mirrored and full grids differ from
// each other (even n_x: other iterates, another stop within the tolerance) but from the
// exact columns (KLU at 1e-13) by as much, ~3e-5.
TEST(FilmReynoldsMirror, DifferenceColumnsAsAccurateAsOnTheFullGrid) {
  for (const int n_x : {12, 13}) {
    for (const CavitationKind cav : {CavitationKind::kGumbel, CavitationKind::kSmooth}) {
      double error[2] = {0.0, 0.0};  // mirrored, full
      for (int variant = 0; variant < 2; ++variant) {
        FilmSpec s = film(cav, n_x);
        s.supply = {SupplyZoneSpec{1.0, 1.3, -1.3e-3, 1.3e-3 + (variant == 1 ? 1e-9 : 0.0), 3e5}};
        ASSERT_EQ(mirrored(s), variant == 0);
        auto psor = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor});
        auto exact =
            make_reynolds_film(s, {.solver = ReynoldsSolverKind::kKlu, .tolerance = 1e-13});
        auto ws = psor->make_workspace();
        auto we = exact->make_workspace();
        for (int i = 0; i < 20; ++i) {
          FilmKinematics k;
          const double eps = 0.5 + 0.02 * i, angle = 0.3 * i;
          k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
          k.eccentricity_rate = Eigen::Vector2d(2e-4, -1e-4);
          k.omega_inner = 1000.0;
          const double h = 1e-4 * s.clearance;
          FilmKinematics plus = k, minus = k;
          plus.eccentricity.x() += h;
          minus.eccentricity.x() -= h;
          const auto column = [&](const FilmModel& m, FilmWorkspace& w) {
            m.compute(k, w);
            return Eigen::Vector2d(
                (m.compute(plus, w).force_on_inner - m.compute(minus, w).force_on_inner) / (2 * h));
          };
          const Eigen::Vector2d reference = column(*exact, *we);
          error[variant] =
              std::max(error[variant], (column(*psor, *ws) - reference).norm() / reference.norm());
        }
      }
      const std::string where =
          "n_x " + std::to_string(n_x) + ", law " + std::to_string(static_cast<int>(cav));
      EXPECT_LT(error[0], 1e-4) << where;
      EXPECT_LT(error[0], 1.5 * error[1]) << where << ": " << error[0] << " against " << error[1];
    }
  }
}

}  // namespace
}  // namespace whirl
