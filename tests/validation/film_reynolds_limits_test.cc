// Reynolds film against the closed-form limits (Ocvirk's short bearing as L/D -> 0,
// Sommerfeld's long bearing with Guembel's half film as L/D -> infinity) and the observed
// order of grid convergence of the force.
//
// Closed forms (Hamrock, Schmid & Jacobson, "Fundamentals of Fluid Film Lubrication",
// 2nd ed., 2004, Ch. 10, short- and infinitely-long-journal-bearing solutions; Childs,
// "Turbomachinery Rotordynamics", 1993, Ch. 3), journal speed omega, bore at rest, pi film;
// components of the force on the journal along (-) and perpendicular to the line of centres:
//   short: W_r = eta omega R L^3 eps^2 / (c^2 (1-eps^2)^2),
//          W_t = pi eta omega R L^3 eps / (4 c^2 (1-eps^2)^(3/2));
//   long (half Sommerfeld): W_r = 12 eta omega R^3 L eps^2 / (c^2 (2+eps^2)(1-eps^2)),
//          W_t = 6 pi eta omega R^3 L eps / (c^2 (2+eps^2)(1-eps^2)^(1/2)).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "film/reynolds_film.h"
#include "support/reynolds_film_case.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d reynolds_rt(const FilmSpec& s, double eps, double omega) {
  auto film = make_reynolds_film(s, ReynoldsOptions{.solver = ReynoldsSolverKind::kKlu});
  auto ws = film->make_workspace();
  const FilmKinematics k = displaced(s, eps, 0.3, omega);
  return radial_tangential(k, film->compute(k, *ws).force_on_inner);
}

Eigen::Vector2d long_rt(const FilmSpec& s, double eps, double omega) {
  const double f = s.viscosity * omega * std::pow(s.radius, 3) * s.length /
                   (s.clearance * s.clearance);
  return {-12 * f * eps * eps / ((2 + eps * eps) * (1 - eps * eps)),
          6 * kPi * f * eps / ((2 + eps * eps) * std::sqrt(1 - eps * eps))};
}

// The neglected circumferential flow is O((L/D)^2) relative to the axial flow, so the
// error against Ocvirk must fall about fourfold per halving of L/D, down to the grid's
// own error: the trapezoid sum of the axial parabola is low by 1/(n_x+1)^2 = 0.16 % at
// n_x = 24 and the phi error at n_phi = 96 is of the same order.
TEST(FilmReynoldsLimits, TendsToShortBearingAsLengthVanishes) {
  const double eps = 0.5, omega = 1000.0;
  double previous = 0.0;
  for (double ld : {0.25, 0.125, 0.0625}) {
    const FilmSpec s = reynolds_film(ld, 96, 24, CavitationKind::kGumbel);
    const Eigen::Vector2d fd = reynolds_rt(s, eps, omega), cf = ocvirk_rt(s, eps, omega);
    const double error = (fd - cf).norm() / cf.norm();
    std::cout << "short: L/D " << ld << " rel. error " << error << "\n";
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.0) << "L/D " << ld;
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.012);
}

// End leakage removes a fraction ~ D/L of the long-bearing load, so the error must halve
// per doubling of L/D (within 10 %), and the force per length tends to Sommerfeld's.
TEST(FilmReynoldsLimits, TendsToLongBearingAsLengthGrows) {
  const double eps = 0.5, omega = 1000.0;
  double previous = 0.0;
  for (double ld : {4.0, 8.0, 16.0}) {
    const FilmSpec s = reynolds_film(ld, 96, static_cast<int>(8 * ld), CavitationKind::kGumbel);
    const Eigen::Vector2d fd = reynolds_rt(s, eps, omega), cf = long_rt(s, eps, omega);
    const double error = (fd - cf).norm() / cf.norm();
    std::cout << "long: L/D " << ld << " rel. error " << error << "\n";
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 2.0, 0.2) << "L/D " << ld;
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.06);
}

// Central differences on a smooth problem are second order: full film (the ambient
// pressure is high enough that nothing cavitates, so the field is smooth), three grids
// with dphi and dx halved each time; Richardson's observed order
// log2((F1 - F2) / (F2 - F3)) must be 2 within 0.15 (the third grid's error is ~0.1 % of
// the force, so the ratio is still in the asymptotic range).
TEST(FilmReynoldsLimits, ForceConvergesAtSecondOrder) {
  const double eps = 0.6, omega = 100.0;
  double f[3];
  const int n_phi[3] = {24, 48, 96}, n_x[3] = {5, 11, 23};
  for (int g = 0; g < 3; ++g) {
    FilmSpec s = reynolds_film(0.5, n_phi[g], n_x[g], CavitationKind::kGumbel);
    s.ambient_pressure = 1e9;
    f[g] = reynolds_rt(s, eps, omega).norm();
  }
  const double order = std::log2((f[0] - f[1]) / (f[1] - f[2]));
  std::cout << "full film |F| " << f[0] << " " << f[1] << " " << f[2] << " observed order "
            << order << "\n";
  EXPECT_NEAR(order, 2.0, 0.15);
}

}  // namespace
}  // namespace whirl::test
