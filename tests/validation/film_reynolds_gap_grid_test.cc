// The Reynolds film on the gap grid (reynolds_grid.h) against Ocvirk's short-bearing closed
// form at eccentricity ratios up to 0.999, where a uniform grid of the same size misses the
// pressure spike at the thinnest film; its observed order of convergence in xi; its limit
// the uniform grid at e = 0; the rotation invariance of the force; and, as a consistency
// check on a lobed bore, where the map centres on e and not on the thinnest film, the same
// limit as a fine uniform grid.
//
// Closed form (Ocvirk; Hamrock, Schmid & Jacobson, "Fundamentals of Fluid Film Lubrication",
// 2nd ed., 2004, Ch. 10; Childs, "Turbomachinery Rotordynamics", 1993, Ch. 3), journal speed
// omega, bore at rest, pi film, force on the journal along (-) and across the line of centres:
//   W_r = eta omega R L^3 eps^2 / (c^2 (1-eps^2)^2),
//   W_t = pi eta omega R L^3 eps / (4 c^2 (1-eps^2)^(3/2)).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "film/reynolds_film.h"
#include "support/reynolds_film_case.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

FilmSpec on_grid(FilmSpec s, PhiGridKind grid) {
  s.phi_grid = grid;
  return s;
}

Eigen::Vector2d force(const FilmSpec& s, const FilmKinematics& k) {
  auto film = make_reynolds_film(s, ReynoldsOptions{.solver = ReynoldsSolverKind::kKlu});
  auto ws = film->make_workspace();
  return film->compute(k, *ws).force_on_inner;
}

// L/D = 0.001: the circumferential flow the short-bearing theory drops is, against the
// axial flow, (L/R)^2 / (2 (1 - eps)) near the thinnest film (its width in phi is
// sqrt(2 (1 - eps))), 2e-3 at eps = 0.999. The grid's axial error is known: the discrete
// solution is the axial parabola at the nodes and its trapezoid sum is low by
// 1/(n_x+1)^2 = 0.59 % at n_x = 12; the closed form is scaled by that. What remains is the
// phi discretization, which on the gap grid at 48 x 12 measures 0.03 % (eps = 0.9), 0.1 %
// (0.99), 0.9 % (0.999); the tolerance 1.5 % leaves room for the finite-L/D terms. The
// uniform 48 x 12 grid is off by 17 % at eps = 0.99 and by 93 % at 0.999.
TEST(FilmReynoldsGapGrid, MatchesTheShortBearingNearlyClosed) {
  const double omega = 1000.0;
  const FilmSpec s = reynolds_film(0.001, 48, 12, CavitationKind::kGumbel);
  const double axial = 1.0 - 1.0 / ((s.n_x + 1.0) * (s.n_x + 1.0));
  for (double eps : {0.9, 0.99, 0.999}) {
    const FilmKinematics k = displaced(s, eps, 0.3, omega);
    const Eigen::Vector2d cf = axial * ocvirk_rt(s, eps, omega);
    const Eigen::Vector2d gap = radial_tangential(k, force(on_grid(s, PhiGridKind::kGap), k));
    const Eigen::Vector2d uni = radial_tangential(k, force(s, k));
    const double e_gap = (gap - cf).norm() / cf.norm(), e_uni = (uni - cf).norm() / cf.norm();
    std::cout << "eps " << eps << ": gap grid error " << e_gap << " (radial "
              << gap[0] / cf[0] - 1 << ", tangential " << gap[1] / cf[1] - 1
              << "), uniform grid error " << e_uni << "\n";
    EXPECT_LT(std::abs(gap[0] / cf[0] - 1), 0.015) << eps;
    EXPECT_LT(std::abs(gap[1] / cf[1] - 1), 0.015) << eps;
    if (eps > 0.95) {
      EXPECT_GT(e_uni, 10 * e_gap) << eps;
    }
  }
}

// Second order in xi: the flux form with h^3 / phi' at half nodes and the load weights
// phi'(xi_j) dxi. A finite bearing (L/D = 0.5) at eps = 0.99 with the line of centres on a
// node (theta = 0, so that the kinks of the clipped pi film at phi = 0 and pi stay on nodes
// of every grid): successive differences of the force over n_phi = 24 .. 192 must fall by
// 2^p, p within 0.3 of 2.
TEST(FilmReynoldsGapGrid, ConvergesAtSecondOrderInXi) {
  const double omega = 1000.0, eps = 0.99;
  std::vector<Eigen::Vector2d> f;
  for (int n_phi : {24, 48, 96, 192}) {
    const FilmSpec s = on_grid(reynolds_film(0.5, n_phi, 12, CavitationKind::kGumbel),
                               PhiGridKind::kGap);
    f.push_back(force(s, displaced(s, eps, 0.0, omega)));
  }
  for (std::size_t i = 0; i + 2 < f.size(); ++i) {
    const double p = std::log2((f[i + 1] - f[i]).norm() / (f[i + 2] - f[i + 1]).norm());
    std::cout << "observed order " << p << "\n";
    EXPECT_NEAR(p, 2.0, 0.3) << i;
  }
}

// At e = 0 the map is the identity: both grids give the same stencil, so the force of a
// pure squeeze is the same to roundoff. Off the centre the nodes move by O(eps) of their
// spacing (|b| = eps/2), so the force's discretization error, O(dxi^2) ~ 1 % at 48 nodes,
// changes by O(eps) of itself: the grids differ by less than 0.01 eps relative (measured
// 2.1e-3 eps). The stiffness and damping at the centre by central differences of step
// 1e-3 c (smooth cavitation, as the stability analysis uses them): the nodes of the two
// evaluations move by 5e-4 of the spacing, changing the ~1 % discretization error by
// ~1e-5, below the tolerance 1e-4 (measured 1.7e-5).
TEST(FilmReynoldsGapGrid, IsTheUniformGridAtTheCentre) {
  const FilmSpec uni = reynolds_film(0.5, 48, 12, CavitationKind::kGumbel);
  const FilmSpec gap = on_grid(uni, PhiGridKind::kGap);
  FilmKinematics k0 = displaced(uni, 0.0, 0.0, 1000.0);
  k0.eccentricity_rate = Eigen::Vector2d(1e-3, 0.0);
  EXPECT_LT((force(gap, k0) - force(uni, k0)).norm(), 1e-12 * force(uni, k0).norm());
  for (double eps : {0.1, 1e-2, 1e-3}) {
    const FilmKinematics k = displaced(uni, eps, 0.4, 1000.0);
    const Eigen::Vector2d a = force(uni, k), b = force(gap, k);
    std::cout << "eps " << eps << ": relative difference " << (b - a).norm() / a.norm() << "\n";
    EXPECT_LT((b - a).norm(), 0.01 * eps * a.norm()) << eps;
  }
  auto coefficients = [&](const FilmSpec& s, double relative_step) {
    const double step = relative_step * s.clearance;
    Eigen::Matrix<double, 2, 4> kc;
    for (int j = 0; j < 4; ++j) {
      FilmKinematics kp = displaced(s, 0.0, 0.0, 1000.0), km = kp;
      Eigen::Vector2d& xp = j < 2 ? kp.eccentricity : kp.eccentricity_rate;
      Eigen::Vector2d& xm = j < 2 ? km.eccentricity : km.eccentricity_rate;
      const double h = j < 2 ? step : step * 1000.0;
      xp[j % 2] += h;
      xm[j % 2] -= h;
      kc.col(j) = -(force(s, kp) - force(s, km)) / (2 * h);
    }
    return kc;
  };
  const FilmSpec su = reynolds_film(0.5, 48, 12, CavitationKind::kSmooth);
  const Eigen::Matrix<double, 2, 4> cu = coefficients(su, 1e-3),
                                    cg = coefficients(on_grid(su, PhiGridKind::kGap), 1e-3);
  std::cout << "coefficients at the centre differ by " << (cg - cu).norm() / cu.norm() << "\n";
  EXPECT_LT((cg - cu).norm(), 1e-4 * cu.norm());
}

// The gap grid follows the line of centres: rotating the eccentricity by any angle rotates
// the force, exactly for multiples of dxi (the map commutes with those rotations) and to
// the grid's error otherwise, where the uniform grid's force depends on where the thin
// film falls between its nodes.
TEST(FilmReynoldsGapGrid, RotatingTheEccentricityRotatesTheForce) {
  const FilmSpec uni = reynolds_film(0.5, 48, 12, CavitationKind::kReynolds);
  const FilmSpec gap = on_grid(uni, PhiGridKind::kGap);
  const double eps = 0.99, dxi = 2 * kPi / uni.n_phi;
  auto rotated_back = [&](const FilmSpec& s, double angle) {
    const FilmKinematics k = displaced(s, eps, angle, 1000.0);
    return radial_tangential(k, force(s, k));
  };
  const Eigen::Vector2d g0 = rotated_back(gap, 0.0), u0 = rotated_back(uni, 0.0);
  for (int steps : {1, 7, 31}) {
    EXPECT_LT((rotated_back(gap, steps * dxi) - g0).norm(), 1e-9 * g0.norm()) << steps;
  }
  double spread_gap = 0.0, spread_uni = 0.0;
  for (double frac : {0.25, 0.5, 0.75}) {
    spread_gap = std::max(spread_gap, (rotated_back(gap, frac * dxi) - g0).norm() / g0.norm());
    spread_uni = std::max(spread_uni, (rotated_back(uni, frac * dxi) - u0).norm() / u0.norm());
  }
  std::cout << "between nodes: gap grid " << spread_gap << ", uniform " << spread_uni << "\n";
  // Gap grid: 0.14 % (its error at 48 nodes and eps = 0.99 is 0.1 %, see above);
  // uniform: 38 %.
  EXPECT_LT(spread_gap, 0.005);
  EXPECT_GT(spread_uni, 20 * spread_gap);
}

// Three-lobe bore (a = 0.25) on a turning ring: the map centres on e (with eps against
// c_nom (1 + a)), while the film has a pressure peak per lobe. The converged solution is
// approximated by the uniform 768 x 12 grid (second order: its phi error is 1/256 of the
// 48-node one, < 1e-4); at 48 x 12 the gap grid must stay within 1 % of it, as the uniform
// grid does (measured: gap 0.07 % / 0.46 %, uniform 0.62 % / 1.5 % at eps 0.5 / 0.7).
TEST(FilmReynoldsGapGrid, LobedBoreReachesTheFineGridLimit) {
  for (double eps : {0.5, 0.7}) {
    FilmSpec s = reynolds_film(0.5, 768, 12, CavitationKind::kReynolds);
    s.profile = ProfileSpec{3, 0.25, 0.1, ProfileSurface::kBore};
    FilmKinematics k = displaced(s, eps, 1.9, 1000.0);
    k.omega_outer = 100.0;
    k.angle_outer = 0.4;
    const Eigen::Vector2d ref = force(s, k);
    s.n_phi = 48;
    const Eigen::Vector2d uni = force(s, k), gap = force(on_grid(s, PhiGridKind::kGap), k);
    std::cout << "lobed, eps " << eps << ": gap grid " << (gap - ref).norm() / ref.norm()
              << ", uniform " << (uni - ref).norm() / ref.norm() << "\n";
    EXPECT_LT((gap - ref).norm(), 0.01 * ref.norm()) << eps;
  }
}

}  // namespace
}  // namespace whirl::test
