// The inverse problem of the Raimondi & Boyd (1958) table, ASLE Trans. 1 (values, sources
// and the film-start caveat in raimondi_boyd_table.h): given their Sommerfeld number,
// analyze_bearing() must converge and return their eccentricity ratio within 0.02 and their
// attitude angle within 2.5 deg where the table gives one, at eps >= 0.4 (at eps = 0.2 the
// free film starts ~3.6 deg later than R&B's, raimondi_boyd_table.h), for the smooth law and
// Swift-Stieber (R&B's condition), at 48x12, 64x16 and 96x24 and two bearing sizes.
// Where R&B give no value the reference is this film's own forward solution at 96x32 (the
// forward test checks it against R&B at L/D 1 and 1/2), so the inverse solve is checked as a
// round trip, attitude included: L/D = 1/4 (no published values in our sources), and every
// Gumbel point, since Gumbel is not R&B's condition (at R&B's S it sits 0.025-0.035 higher in
// eps and 3-5 deg off their attitude, as the forward test expects of it).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "film/reynolds_film.h"
#include "stability/bearing_analysis.h"
#include "support/reynolds_film_case.h"
#include "support/raimondi_boyd_table.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

// R&B print three figures and solved on a coarse grid; our 48x12 grid error in eps at a
// given S is below 0.01 (the smooth law's cut-off and Gumbel's clipping move it less).
constexpr double kEccentricityTolerance = 0.02;
constexpr double kAttitudeToleranceDeg = 2.5;
constexpr double kSpeedHz = 50.0;

struct BearingSize {
  const char* name;
  double radius, clearance, viscosity;  // m, m, Pa s
};
// A 100 mm journal with R/c = 1000, and a turbocharger-size one (R 3.75 mm, R/c = 300).
const BearingSize kSizes[] = {{"D 100 mm, R/c 1000", 0.05, 50e-6, 0.02},
                              {"D 7.5 mm, R/c 300", 3.75e-3, 12.5e-6, 0.005}};

FilmSpec film_spec(const BearingSize& size, double ld, CavitationKind law, int n_phi, int n_x) {
  FilmSpec s;
  s.radius = size.radius;
  s.length = ld * 2.0 * size.radius;
  s.clearance = size.clearance;
  s.viscosity = size.viscosity;
  s.model = FilmModelKind::kReynolds;
  s.cavitation = law;
  s.n_phi = n_phi;
  s.n_x = n_x;
  return s;
}

struct Forward {
  double sommerfeld, attitude_deg;
};

// The film's Sommerfeld number and attitude angle at eps (the forward problem, 96x32).
Forward forward(double ld, double eps, CavitationKind law) {
  const FilmSpec s = reynolds_film(ld, 96, 32, law);
  auto film = make_reynolds_film(s);
  auto ws = film->make_workspace();
  const double omega = 2.0 * kPi * kSpeedHz;
  const FilmKinematics k = displaced(s, eps, 0.0, omega);
  const Eigen::Vector2d rt = radial_tangential(k, film->compute(k, *ws).force_on_inner);
  const double sommerfeld = std::pow(s.radius / s.clearance, 2) * s.viscosity * kSpeedHz *
                            s.length * 2.0 * s.radius / rt.norm();
  return {sommerfeld, std::atan2(rt.y(), -rt.x()) * 180.0 / kPi};
}

struct Case {
  double ld;
  RaimondiBoydRow row;   // the reference: R&B's, or the forward solution's
  bool published;        // R&B's values (else the forward solution's)
};

std::vector<Case> cases(CavitationKind law) {
  std::vector<Case> out;
  const auto add = [&](double ld, const RaimondiBoydRow& r) {
    if (law == CavitationKind::kGumbel) {
      const Forward f = forward(ld, r.eps, law);
      out.push_back({ld, {r.eps, f.sommerfeld, f.attitude_deg}, false});
    } else {
      out.push_back({ld, r, true});
    }
  };
  for (const RaimondiBoydRow& r : kRaimondiBoydLengthEqualsDiameter) add(1.0, r);
  add(1.0, kRaimondiBoydLengthEqualsDiameterEps09);
  for (const RaimondiBoydRow& r : kRaimondiBoydLengthHalfDiameter) add(0.5, r);
  for (double eps : {0.2, 0.4, 0.6, 0.8, 0.9}) {
    const Forward f = forward(0.25, eps, law);
    out.push_back({0.25, {eps, f.sommerfeld, f.attitude_deg}, false});
  }
  return out;
}

// One bearing size, law and grid: every table point (the speeds of one analyze_bearing call
// are the same here; each point is its own call, so that none starts from another).
void check(const BearingSize& size, CavitationKind law, const char* law_name, int n_phi, int n_x) {
  for (const Case& c : cases(law)) {
    const FilmSpec s = film_spec(size, c.ld, law, n_phi, n_x);
    const auto film = make_reynolds_film(s);
    BearingAnalysisOptions o;
    o.speeds_hz = {kSpeedHz};
    const double r_over_c = s.radius / s.clearance;
    o.load = r_over_c * r_over_c * s.viscosity * kSpeedHz * s.length * 2.0 * s.radius /
             c.row.sommerfeld;
    o.coefficients = false;
    const BearingPoint p = analyze_bearing(*film, o).points.front();
    const std::string where = fmt::format("{}, {} {}x{}, L/D {}, eps {} (S {:.4g})", size.name,
                                          law_name, n_phi, n_x, c.ld, c.row.eps, c.row.sommerfeld);
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << where << ": " << p.message;
    std::cout << where << ": eps " << p.eccentricity_ratio << ", attitude "
              << p.attitude_angle_deg << " deg (" << (c.published ? "R&B " : "forward ")
              << c.row.attitude_deg << "), residual "
              << p.force_residual << ", " << p.iterations << " iterations\n";
    EXPECT_NEAR(p.eccentricity_ratio, c.row.eps, kEccentricityTolerance) << where;
    if (c.row.attitude_deg > 0.0 && (c.row.eps >= 0.4 || !c.published)) {
      EXPECT_NEAR(p.attitude_angle_deg, c.row.attitude_deg, kAttitudeToleranceDeg) << where;
    }
  }
}

// Under AddressSanitizer (CI runs this suite there for memory errors, ~10x slower) only the
// 48x12 grid of the small bearing: the same code paths at a sixth of the 2.5 s in Release.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

void check_law(CavitationKind law, const char* name) {
  const std::vector<std::pair<int, int>> grids =
      kSanitized ? std::vector<std::pair<int, int>>{{48, 12}}
                 : std::vector<std::pair<int, int>>{{48, 12}, {64, 16}, {96, 24}};
  for (const BearingSize& size : kSizes) {
    if (kSanitized && &size == &kSizes[0]) continue;
    for (const auto& [n_phi, n_x] : grids) check(size, law, name, n_phi, n_x);
  }
}

TEST(BearingEquilibriumTable, SwiftStieberReturnsRaimondiBoyd) {
  check_law(CavitationKind::kReynolds, "reynolds");
}
TEST(BearingEquilibriumTable, SmoothReturnsRaimondiBoyd) {
  check_law(CavitationKind::kSmooth, "smooth");
}
TEST(BearingEquilibriumTable, GumbelReturnsRaimondiBoyd) {
  check_law(CavitationKind::kGumbel, "gumbel");
}

}  // namespace
}  // namespace whirl::test
