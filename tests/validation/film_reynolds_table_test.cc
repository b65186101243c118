// Reynolds film against the published finite-bearing table of Raimondi & Boyd (1958),
// ASLE Trans. 1 (values, sources and the film-start caveat in raimondi_boyd_table.h): the
// film evaluated at R&B's eccentricity ratios must give their Sommerfeld number and, at
// eps >= 0.6, their attitude angle (at eps 0.2 and 0.4 printed, not asserted).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "film/reynolds_film.h"
#include "support/reynolds_film_case.h"
#include "support/raimondi_boyd_table.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

using Row = RaimondiBoydRow;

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
  check_table(1.0, kRaimondiBoydLengthEqualsDiameter);
}

TEST(FilmReynoldsTable, RaimondiBoydLengthHalfDiameter) {
  check_table(0.5, kRaimondiBoydLengthHalfDiameter);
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
