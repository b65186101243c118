// Unit tests of the Reynolds film's gap grid (reynolds_grid.h): the map against the closed
// form phi - theta = 2 atan(k tan((xi - theta)/2)) and Sommerfeld's k = sqrt((1-eps)/(1+eps))
// (Hamrock, Schmid & Jacobson, "Fundamentals of Fluid Film Lubrication", 2nd ed., 2004,
// Ch. 10), its bound, periodicity and smoothness at e = 0, the M-matrix and symmetry of
// the mapped stencil (the case key phi_grid: case_reader_test).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "film/film_geometry.h"
#include "film/reynolds_film.h"
#include "film/reynolds_grid.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;

FilmSpec gap_film() {
  FilmSpec s = test::plain_film(0.01, 0.01, 10e-6, 0.01, FilmModelKind::kReynolds);
  s.cavitation = CavitationKind::kReynolds;
  s.phi_grid = PhiGridKind::kGap;
  return s;
}

FilmKinematics at(const FilmSpec& s, double eps, double theta) {
  FilmKinematics k;
  k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  k.eccentricity_rate = Eigen::Vector2d(2e-4, -1e-4);
  k.omega_inner = 1000.0;
  return k;
}

ReynoldsColumns columns(const FilmSpec& s, const FilmKinematics& k) {
  const FilmGeometry g(s);
  const ReynoldsGrid grid(s, g);
  ReynoldsColumns c;
  grid.evaluate_columns(k, c);
  return c;
}

Eigen::VectorXd node_angles(const FilmSpec& s, const FilmKinematics& k) {
  const FilmGeometry g(s);
  return ReynoldsGrid(s, g).node_angles(columns(s, k));
}

// Angle in (-pi, pi].
double wrapped(double a) { return std::remainder(a, 2 * kPi); }

// Below the bound the map is Sommerfeld's substitution: |b| = eps / (1 + sqrt(1 - eps^2)),
// i.e. k = (1 - |b|)/(1 + |b|) = sqrt((1 - eps)/(1 + eps)); the cap (b/b_max)^8 changes it
// by (b/b_max)^8 / 8 relative, 3e-6 at eps = 0.3 and 1e-3 at eps = 0.6.
TEST(FilmReynoldsGapMap, IsSommerfeldsSubstitutionBelowTheBound) {
  for (double eps : {0.01, 0.3, 0.6}) {
    const double b = std::abs(gap_map_parameter(eps, 0.0, 0.0));
    const double k = (1 - b) / (1 + b);
    EXPECT_NEAR(k, std::sqrt((1 - eps) / (1 + eps)), 2e-3 * k) << eps;
  }
  // Bounded: k tends to kGapGridMinStretch as the film closes, never below it (the cap
  // leaves k = 0.116 at eps = 0.999, 0.112 at 0.99999).
  for (double eps : {0.999, 0.99999}) {
    const double b = std::abs(gap_map_parameter(0.0, eps, 0.0));
    const double k = (1 - b) / (1 + b);
    EXPECT_GT(k, kGapGridMinStretch) << eps;
    EXPECT_LT(k, 1.2 * kGapGridMinStretch) << eps;
  }
  // A profile: eps against the largest clearance c_nom (1 + a).
  EXPECT_NEAR(std::abs(gap_map_parameter(0.6, 0.0, 0.2)),
              std::abs(gap_map_parameter(0.5, 0.0, 0.0)), 1e-15);
}

// The nodes are the closed form phi - theta = 2 atan(k tan((xi - theta)/2)) at xi_j, the
// metric its derivative k / (cos^2((xi - theta)/2) + k^2 sin^2((xi - theta)/2)), and the
// node's cos/sin are those of its angle; the nodes increase over one period.
TEST(FilmReynoldsGapMap, NodesFollowTheClosedForm) {
  const FilmSpec s = gap_film();
  for (double eps : {0.5, 0.999}) {
    const double theta = 2.2;
    const FilmKinematics k = at(s, eps, theta);
    const ReynoldsColumns c = columns(s, k);
    const Eigen::VectorXd phi_j = node_angles(s, k);
    const double b = std::abs(gap_map_parameter(eps * std::cos(theta), eps * std::sin(theta), 0));
    const double kk = (1 - b) / (1 + b);
    const double dxi = 2 * kPi / s.n_phi;
    for (int j = 0; j < s.n_phi; ++j) {
      const double u = wrapped(j * dxi - theta);
      const double phi = theta + 2 * std::atan(kk * std::tan(u / 2));
      EXPECT_NEAR(wrapped(phi_j[j] - phi), 0.0, 1e-12) << j;
      const double cu = std::cos(u / 2), su = std::sin(u / 2);
      EXPECT_NEAR(c.metric[j], kk / (cu * cu + kk * kk * su * su), 1e-12 * c.metric[j]) << j;
      EXPECT_NEAR(c.cos_phi[j], std::cos(phi_j[j]), 1e-14);
      EXPECT_NEAR(c.sin_phi[j], std::sin(phi_j[j]), 1e-14);
      const int jn = (j + 1) % s.n_phi;
      const double step = phi_j[jn] - phi_j[j] + (jn == 0 ? 2 * kPi : 0.0);
      EXPECT_GT(step, 0.0) << j;
    }
    // phi' is the Poisson kernel 1 + 2 sum_n (-|b|)^n cos(n (xi - theta)), so its
    // trapezoid sum over the N nodes xi_j = j dxi keeps the harmonics n = m N (N even):
    // 2 pi (1 + 2 sum_m |b|^(m N) cos(m N theta)).
    double aliased = 1.0;
    for (int m = 1; m < 20; ++m) {
      aliased += 2 * std::pow(b, m * s.n_phi) * std::cos(m * s.n_phi * theta);
    }
    EXPECT_NEAR(c.metric.sum() * dxi, 2 * kPi * aliased, 1e-12) << eps;
    EXPECT_NEAR(c.metric.minCoeff(), kk, 0.05 * kk) << eps;  // the node nearest theta
  }
}

// At e = 0 the map is the identity (b = 0): the columns are those of the uniform grid.
// Near e = 0, b is linear in e (|b| = eps/2 + O(eps^3)), so the nodes depend smoothly on
// e through the origin, with no cone from |e| or from the direction of e.
TEST(FilmReynoldsGapMap, IsTheIdentityAtTheCentreAndSmoothThroughIt) {
  FilmSpec s = gap_film();
  const ReynoldsColumns c = columns(s, at(s, 0.0, 0.0));
  const Eigen::VectorXd c_phi = node_angles(s, at(s, 0.0, 0.0));
  s.phi_grid = PhiGridKind::kUniform;
  const ReynoldsColumns u = columns(s, at(s, 0.0, 0.0));
  const Eigen::VectorXd u_phi = node_angles(s, at(s, 0.0, 0.0));
  for (int j = 0; j < s.n_phi; ++j) {
    EXPECT_EQ(c_phi[j], u_phi[j]);
    EXPECT_EQ(c.metric[j], 1.0);
    EXPECT_EQ(c.h[j], u.h[j]);
  }
  for (double d : {1e-3, 1e-5}) {
    const std::complex<double> bp = gap_map_parameter(d, 0.0, 0.0);
    const std::complex<double> bm = gap_map_parameter(-d, 0.0, 0.0);
    EXPECT_NEAR(bp.real(), d / 2, d * d * d);
    EXPECT_NEAR((bp + bm).real(), 0.0, 1e-18);  // odd in e
    const std::complex<double> by = gap_map_parameter(0.0, d, 0.0);
    EXPECT_NEAR(by.imag(), d / 2, d * d * d);
  }
}

// The mapped stencil keeps the M-matrix property and is symmetric (reynolds_grid.h).
TEST(FilmReynoldsGapMap, StencilIsASymmetricMMatrix) {
  const FilmSpec s = gap_film();
  const FilmGeometry g(s);
  const ReynoldsGrid grid(s, g);
  const FilmKinematics k = at(s, 0.999, 0.7);
  ReynoldsColumns c;
  ReynoldsStencil st;
  grid.evaluate_columns(k, c);
  grid.assemble(k, c, st);
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    EXPECT_GT(st.a_e[i], 0.0);
    EXPECT_GT(st.a_w[i], 0.0);
    EXPECT_GE(st.a_n[i], 0.0);
    EXPECT_GE(st.a_s[i], 0.0);
    EXPECT_GE(st.a_p[i], (st.a_e[i] + st.a_w[i] + st.a_n[i] + st.a_s[i]) * (1 - 1e-14));
    const int e = grid.neighbour(ReynoldsGrid::kEast, i);
    EXPECT_NEAR(st.a_e[i], st.a_w[e], 1e-13 * st.a_e[i]) << i;
    const int n = grid.neighbour(ReynoldsGrid::kNorth, i);
    if (n >= 0) {
      EXPECT_NEAR(st.a_n[i], st.a_s[n], 1e-13 * st.a_n[i]) << i;
    }
  }
}

// The pressure field's column angles: the mapped nodes of the last state on the gap grid,
// the fixed nodes on the uniform grid.
TEST(FilmReynoldsGapMap, FieldAnglesAreThoseOfTheLastState) {
  FilmSpec s = gap_film();
  const FilmKinematics k = at(s, 0.95, 1.0);
  auto film = make_reynolds_film(s);
  auto ws = film->make_workspace();
  film->compute(k, *ws);
  const Eigen::VectorXd expected = node_angles(s, k);
  EXPECT_EQ(reynolds_field_phi(*ws), expected);
  s.phi_grid = PhiGridKind::kUniform;
  auto uniform = make_reynolds_film(s);
  auto wu = uniform->make_workspace();
  uniform->compute(k, *wu);
  EXPECT_EQ(reynolds_field_phi(*wu), reynolds_phi_nodes(s));
}

TEST(FilmReynoldsGapMap, RefusesSupplyZones) {
  FilmSpec s = gap_film();
  s.supply = {SupplyZoneSpec{1.0, 1.3, -0.002, 0.002, 3e5}};
  try {
    make_reynolds_film(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("phi_grid = gap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace whirl
