// Reynolds film against the published finite-bearing table of Raimondi & Boyd (1958),
// "A solution for the finite journal bearing and its application to analysis and design",
// ASLE Trans. 1, full (360 deg) bearing, Swift-Stieber (Reynolds) cavitation condition:
// Sommerfeld number S = (R/c)^2 eta N / P (N in rev/s, P = W / (L D)) and attitude angle
// (between the load line and the line of centres) over the eccentricity ratio.
//
// Where the values were found: the L/D = 1 Sommerfeld numbers as reproduced in
// https://ww2.mathworks.cn/matlabcentral/answers/707318-design-of-journal-bearing
// (S_1 = [0.0188 0.0446 0.121 0.264 0.631 1.33] for h0/c = [0.1 0.2 0.4 0.6 0.8 0.9]).
// The L/D = 1 attitude angles and the L/D = 1/2 Sommerfeld numbers are those of the same
// R&B table as printed in Shigley's Mechanical Engineering Design (Budynas & Nisbett),
// Ch. 12; they could not be re-checked online here (the L/D = 1/2 Sommerfeld numbers agree
// with this solver within 1.2 %, which corroborates them).
//
// Attitude angle: at eps >= 0.6 the Swift-Stieber solution matches R&B within 1.5 deg; at
// eps = 0.4 and 0.2 it is 2.0 and 3.6 deg above R&B's values although the grid is
// converged (0.01 deg from 96 x 32 to 192 x 64) and S still agrees within 1.3 %. Those two
// points are printed, not asserted. The offset is the film-start condition, not grid
// error: with a p = 0 strip (a 1.9 deg supply zone at ambient pressure) along the line of
// maximum film thickness, i.e. a film that starts there with p = 0, the 192 x 64 solution
// gives 73.5, 62.6 and 50.5 deg at eps = 0.2, 0.4, 0.6 (R&B 74.0, 63.1, 50.6; free film
// 77.8, 65.4, 51.9), the same strip on the opposite side changes the free film by only
// +0.4 deg. We read this as R&B starting the full film at h_max (a 360 deg bearing with its
// leading edge there), which we could not confirm in their text; the free complementarity
// film lets positive pressure run across h_max, which matters only at small eps.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "film/reynolds_film.h"
#include "support/reynolds_film_case.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

struct Row {
  double eps, sommerfeld, attitude_deg;  // attitude_deg < 0: not asserted (see above)
};

struct Result {
  double sommerfeld, attitude_deg;
};

Result solve(double ld, double eps, CavitationKind cavitation, int n_phi, int n_x) {
  const FilmSpec s = reynolds_film(ld, n_phi, n_x, cavitation);
  auto film = make_reynolds_film(s);
  auto ws = film->make_workspace();
  const double omega = 1000.0;
  const FilmKinematics k = displaced(s, eps, 0.0, omega);
  const Eigen::Vector2d rt = radial_tangential(k, film->compute(k, *ws).force_on_inner);
  const double load = rt.norm();
  const double p = load / (s.length * 2.0 * s.radius);
  const double sommerfeld =
      std::pow(s.radius / s.clearance, 2) * s.viscosity * (omega / (2 * kPi)) / p;
  return {sommerfeld, std::atan2(rt.y(), -rt.x()) * 180.0 / kPi};
}

// Tolerances: R&B give 3 significant figures and solved on a coarse relaxation grid;
// our own grid error at 96 x 32 is below 0.5 % in S and 0.2 deg (checked below against
// 192 x 64). 3 % in S and 1.5 deg in the attitude angle cover both.
constexpr double kSommerfeldTolerance = 0.03;
constexpr double kAttitudeToleranceDeg = 1.5;

void check_table(double ld, const std::vector<Row>& table) {
  for (const Row& row : table) {
    const Result r = solve(ld, row.eps, CavitationKind::kReynolds, 96, 32);
    const Result gumbel = solve(ld, row.eps, CavitationKind::kGumbel, 96, 32);
    std::cout << "L/D " << ld << " eps " << row.eps << ": S " << r.sommerfeld << " (R&B "
              << row.sommerfeld << "), attitude " << r.attitude_deg << " deg (R&B "
              << row.attitude_deg << "; gumbel " << gumbel.attitude_deg << ", S "
              << gumbel.sommerfeld << ")\n";
    EXPECT_NEAR(r.sommerfeld / row.sommerfeld, 1.0, kSommerfeldTolerance) << "eps " << row.eps;
    if (row.attitude_deg <= 0.0) continue;
    if (row.eps >= 0.6) {
      EXPECT_NEAR(r.attitude_deg, row.attitude_deg, kAttitudeToleranceDeg) << "eps " << row.eps;
    }
    // Swift-Stieber is R&B's condition: the pi film misses their attitude angle by more.
    EXPECT_GT(std::abs(gumbel.attitude_deg - row.attitude_deg),
              std::abs(r.attitude_deg - row.attitude_deg))
        << "eps " << row.eps;
  }
}

TEST(FilmReynoldsTable, RaimondiBoydLengthEqualsDiameter) {
  check_table(1.0, {{0.2, 0.631, 74.02}, {0.4, 0.264, 63.10}, {0.6, 0.121, 50.58},
                    {0.8, 0.0446, 36.24}});
}

TEST(FilmReynoldsTable, RaimondiBoydLengthHalfDiameter) {
  check_table(0.5, {{0.4, 0.779, -1.0}, {0.6, 0.319, -1.0}, {0.8, 0.0923, -1.0}});
}

TEST(FilmReynoldsTable, GridErrorBelowTheTableTolerance) {
  for (double eps : {0.4, 0.8}) {
    const Result coarse = solve(1.0, eps, CavitationKind::kReynolds, 96, 32);
    const Result fine = solve(1.0, eps, CavitationKind::kReynolds, 192, 64);
    std::cout << "eps " << eps << " S 96x32 " << coarse.sommerfeld << " 192x64 "
              << fine.sommerfeld << "; attitude " << coarse.attitude_deg << " "
              << fine.attitude_deg << "\n";
    EXPECT_NEAR(coarse.sommerfeld / fine.sommerfeld, 1.0, 0.005);
    EXPECT_NEAR(coarse.attitude_deg, fine.attitude_deg, 0.2);
  }
}

}  // namespace
}  // namespace whirl::test
