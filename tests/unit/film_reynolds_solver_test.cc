// Unit tests of the Reynolds film: grid columns against FilmGeometry, the M-matrix
// property of the stencil, its repeated rows and axial-end rows, the smooth cavitation law
// against its smoothstep definition, PSOR against KLU for every cavitation law, PSOR's
// packing of repeated rows, warm starts, the closed-form concentric (Petroff) torque, the
// film's torque balance, loads bookkeeping, error reporting and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "film/film_geometry.h"
#include "film/reynolds_cavitation.h"
#include "film/reynolds_film.h"
#include "film/reynolds_grid.h"
#include "film/reynolds_psor_solver.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;

FilmSpec film(CavitationKind cav = CavitationKind::kReynolds) {
  FilmSpec s = test::plain_film(0.01, 0.01, 10e-6, 0.01, FilmModelKind::kReynolds);
  s.cavitation = cav;
  return s;
}

FilmKinematics state(const FilmSpec& s, double eps, double phi) {
  FilmKinematics k;
  k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  k.eccentricity_rate = Eigen::Vector2d(2e-4, -1e-4);
  k.omega_inner = 1000.0;
  k.omega_outer = 150.0;
  k.angle_outer = 0.4;
  return k;
}

FilmSpec profiled_with_zone(CavitationKind cav) {
  FilmSpec s = film(cav);
  s.profile = ProfileSpec{3, 0.25, 0.1, ProfileSurface::kBore};
  s.supply = {SupplyZoneSpec{1.0, 1.3, -0.002, 0.0013, 3e5}};
  return s;
}

TEST(FilmReynoldsGrid, ColumnsMatchFilmGeometry) {
  const FilmSpec s = profiled_with_zone(CavitationKind::kReynolds);
  const FilmGeometry g(s);
  const ReynoldsGrid grid(s, g);
  const FilmKinematics k = state(s, 0.4, 2.0);
  ReynoldsColumns c;
  grid.evaluate_columns(k, c);
  for (int j = 0; j < s.n_phi; ++j) {
    const double phi = grid.phi(j);
    EXPECT_NEAR(c.h[j], g.thickness(phi, k), 1e-12 * s.clearance);
    EXPECT_NEAR(c.dh[j], g.thickness_slope(phi, k), 1e-12 * s.clearance);
    EXPECT_NEAR(c.h_face[j], g.thickness(phi + 0.5 * grid.dphi(), k), 1e-12 * s.clearance);
  }
}

// At eps = 0.99 the expanded form's cell Peclet number 3 |h'| dphi / (2h) exceeds 1 near
// the minimum film; the flux form must still give an M-matrix (also at cut cells).
// 65536 x 65536 nodes overflowed int in size() (a crash); the count is size_t and a grid
// beyond int node indices is refused before anything is allocated.
TEST(FilmReynoldsGrid, NodeCountDoesNotOverflow) {
  FilmSpec s = film();
  s.n_phi = 65536;
  s.n_x = 65536;
  const FilmGeometry g(s);
  EXPECT_THROW((void)ReynoldsGrid(s, g), std::invalid_argument);
  s.n_phi = 48;
  s.n_x = 12;
  EXPECT_EQ(ReynoldsGrid(s, g).size(), 576u);
}

TEST(FilmReynoldsGrid, StencilIsAnMMatrixAtHighEccentricity) {
  FilmSpec s = film();
  s.supply = {SupplyZoneSpec{0.05, 0.4, -0.001, 0.003, 2e5}};
  const FilmGeometry g(s);
  const ReynoldsGrid grid(s, g);
  const FilmKinematics k = state(s, 0.99, 0.2);
  ReynoldsColumns c;
  ReynoldsStencil st;
  grid.evaluate_columns(k, c);
  grid.assemble(k, c, st);
  double peclet = 0.0;
  for (int j = 0; j < s.n_phi; ++j) {
    peclet = std::max(peclet, 3 * std::abs(c.dh[j]) * grid.dphi() / (2 * c.h[j]));
  }
  EXPECT_GT(peclet, 1.0);
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    EXPECT_GE(st.a_e[i], 0.0);
    EXPECT_GE(st.a_w[i], 0.0);
    EXPECT_GE(st.a_n[i], 0.0);
    EXPECT_GE(st.a_s[i], 0.0);
    EXPECT_GE(st.a_p[i], (st.a_e[i] + st.a_w[i] + st.a_n[i] + st.a_s[i]) * (1 - 1e-14));
  }
}

// Cut cells: an arm entering a zone ends on its boundary with alpha = the fraction outside.
TEST(FilmReynoldsGrid, CutArmsEndOnTheZoneBoundary) {
  FilmSpec s = film();
  const double dphi = 2 * kPi / s.n_phi;
  s.supply = {SupplyZoneSpec{10.3 * dphi, 14.6 * dphi, -0.001, 0.001, 2e5}};
  const FilmGeometry g(s);
  const ReynoldsGrid grid(s, g);
  const int k_mid = s.n_x / 2;  // x = +0.38 mm, inside the zone's axial range
  const int west_of_zone = 10 + s.n_phi * k_mid, east_of_zone = 15 + s.n_phi * k_mid;
  EXPECT_TRUE(grid.is_dirichlet(11 + s.n_phi * k_mid));
  EXPECT_FALSE(grid.is_dirichlet(west_of_zone));
  EXPECT_TRUE(grid.arm_ends_on_boundary(ReynoldsGrid::kEast, west_of_zone));
  EXPECT_NEAR(grid.arm_fraction(ReynoldsGrid::kEast, west_of_zone), 0.3, 1e-12);
  EXPECT_NEAR(grid.arm_fraction(ReynoldsGrid::kWest, east_of_zone), 0.4, 1e-12);
  EXPECT_FALSE(grid.arm_ends_on_boundary(ReynoldsGrid::kWest, west_of_zone));
}

// The rows the stencil marks as repeats (the PSOR packing copies them) are bit for bit the
// previous row, on the uniform grid with a zone and on the gap grid; on a plain film all rows
// but the three at and next to the axial ends are, and the end rows are the interior row
// with the arm to x = +-L/2 moved into b at the ambient pressure (eq. (6), Dirichlet end).
TEST(FilmReynoldsGrid, RepeatedRowsAndAxialEndRows) {
  FilmSpec gap = film();
  gap.phi_grid = PhiGridKind::kGap;
  for (const FilmSpec& s : {film(), profiled_with_zone(CavitationKind::kReynolds), gap}) {
    const FilmGeometry g(s);
    const ReynoldsGrid grid(s, g);
    const FilmKinematics k = state(s, 0.7, 0.3);
    ReynoldsColumns c;
    ReynoldsStencil st;
    grid.evaluate_columns(k, c);
    grid.assemble(k, c, st);
    ASSERT_EQ(static_cast<int>(st.repeats.size()), s.n_x);
    int repeats = 0;
    for (int kk = 1; kk < s.n_x; ++kk) {
      if (!st.repeats[kk]) continue;
      ++repeats;
      for (const Eigen::VectorXd* v : {&st.a_e, &st.a_w, &st.a_n, &st.a_s, &st.a_p, &st.b}) {
        const double* row = v->data() + s.n_phi * kk;
        EXPECT_EQ(std::memcmp(row, row - s.n_phi, s.n_phi * sizeof(double)), 0) << kk;
      }
    }
    EXPECT_EQ(st.repeats[0], 0);
    if (!s.supply.empty()) continue;
    EXPECT_EQ(repeats, s.n_x - 3);
    const int np = s.n_phi, top = np * (s.n_x - 1);
    for (int j = 0; j < np; ++j) {
      const double p_amb = s.ambient_pressure;
      EXPECT_EQ(st.a_s[j], 0.0);
      EXPECT_EQ(st.a_n[j], st.a_n[j + np]);
      EXPECT_NEAR(st.b[j], st.b[j + np] + st.a_s[j + np] * p_amb, 1e-14 * std::abs(st.b[j]));
      EXPECT_EQ(st.a_n[j + top], 0.0);
      EXPECT_EQ(st.a_s[j + top], st.a_s[j + top - np]);
      EXPECT_NEAR(st.b[j + top], st.b[j + top - np] + st.a_n[j + top - np] * p_amb,
                  1e-14 * std::abs(st.b[j + top]));
      EXPECT_EQ(st.a_p[j], st.a_p[j + np]);
      EXPECT_EQ(st.a_p[j + top], st.a_p[j + np]);
    }
  }
}

// The smooth law's evaluation (reynolds_cavitation.h, in u = 2 delta t) against its
// definition G = p* + y+ - 2 delta t (1 - t^2 + t^3 / 2), t = min(y+ / (2 delta), 1):
// identity above p_c, p_c - delta below p_c - 2 delta, and a NaN stays a NaN (the SOR's
// change then never meets the tolerance instead of converging on a bad field).
TEST(FilmReynoldsCavitation, SmoothLawMatchesItsSmoothstepDefinition) {
  const CavitationLaw law{CavitationKind::kSmooth, 1e5, 2e4};
  for (double p = law.p_cav - 3 * law.delta; p <= law.p_cav + law.delta; p += 0.01 * law.delta) {
    const double yp = std::max(law.p_cav - p, 0.0);
    const double t = std::min(yp / (2 * law.delta), 1.0);
    const double expected = p + yp - 2 * law.delta * t * (1 - t * t + 0.5 * t * t * t);
    // 1e-15 of the pressures involved: a few roundings.
    EXPECT_NEAR(law.smooth_value(p), expected, 1e-15 * 4 * law.p_cav) << p;
  }
  EXPECT_EQ(law.smooth_value(law.p_cav + 1.0), law.p_cav + 1.0);
  EXPECT_NEAR(law.smooth_value(law.p_cav - 5 * law.delta), law.p_cav - law.delta,
              1e-15 * 4 * law.p_cav);
  EXPECT_TRUE(std::isnan(law.smooth_value(std::numeric_limits<double>::quiet_NaN())));
}

class SolverAgreement : public ::testing::TestWithParam<CavitationKind> {};

// Both solvers run to 1e-10 of the pressure scale; SOR's update-based test leaves an
// error of a few times that (rho / (1 - rho) with rho ~ 0.7), so the loads agree to 1e-7.
TEST_P(SolverAgreement, PsorMatchesKlu) {
  const FilmSpec s = profiled_with_zone(GetParam());
  auto psor = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor, .tolerance = 1e-10});
  auto klu = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kKlu, .tolerance = 1e-10});
  auto ws_p = psor->make_workspace();
  auto ws_k = klu->make_workspace();
  for (double eps : {0.3, 0.7, 0.9}) {
    const FilmKinematics k = state(s, eps, 2.5);
    const FilmLoads a = psor->compute(k, *ws_p);
    const FilmLoads b = klu->compute(k, *ws_k);
    EXPECT_EQ(reynolds_solve_stats(*ws_p).solver, ReynoldsSolverKind::kPsor);
    EXPECT_FALSE(reynolds_solve_stats(*ws_p).fell_back);
    EXPECT_EQ(reynolds_solve_stats(*ws_k).solver, ReynoldsSolverKind::kKlu);
    EXPECT_LT((a.force_on_inner - b.force_on_inner).norm(), 1e-7 * b.force_on_inner.norm())
        << "eps " << eps;
    EXPECT_NEAR(a.torque_on_inner, b.torque_on_inner, 1e-7 * std::abs(b.torque_on_inner));
    EXPECT_NEAR(a.max_pressure, b.max_pressure, 1e-7 * b.max_pressure);
  }
}

INSTANTIATE_TEST_SUITE_P(Cavitation, SolverAgreement,
                         ::testing::Values(CavitationKind::kGumbel, CavitationKind::kReynolds,
                                           CavitationKind::kSmooth));

// The projected SOR's packing copies the rows the stencil marks as repeats: the same sweeps
// and bit for bit the same field as packing every row (repeats not known), for every law,
// on a plain film (most rows repeat) and with a zone.
TEST(FilmReynoldsSolver, PackingRepeatedRowsEqualsPackingEveryRow) {
  for (const CavitationKind cav :
       {CavitationKind::kGumbel, CavitationKind::kReynolds, CavitationKind::kSmooth}) {
    for (const FilmSpec& s : {film(cav), profiled_with_zone(cav)}) {
      const FilmGeometry g(s);
      const ReynoldsGrid grid(s, g);
      const FilmKinematics k = state(s, 0.7, 0.3);
      ReynoldsColumns c;
      ReynoldsStencil st;
      grid.evaluate_columns(k, c);
      grid.assemble(k, c, st);
      ReynoldsStencil every_row = st;
      every_row.repeats.clear();
      const CavitationLaw law{cav, s.cavitation_pressure, 1e3};
      Eigen::VectorXd p = Eigen::VectorXd::Constant(grid.size(), s.ambient_pressure);
      for (int i : grid.dirichlet_nodes()) p[i] = grid.dirichlet_value(i);
      Eigen::VectorXd q = p;
      ReynoldsPsorSolver a(grid, 0.0), b(grid, 0.0);
      const int sweeps = a.solve(st, law, s.ambient_pressure, 1e-8, 2000, p);
      EXPECT_GT(sweeps, 0);
      EXPECT_EQ(b.solve(every_row, law, s.ambient_pressure, 1e-8, 2000, q), sweeps);
      EXPECT_EQ(std::memcmp(p.data(), q.data(), p.size() * sizeof(double)), 0)
          << static_cast<int>(cav) << " " << s.supply.size();
    }
  }
}

TEST(FilmReynoldsSolver, WarmStartGivesTheColdAnswerInFewerSweeps) {
  const FilmSpec s = film();
  auto model = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor});
  auto warm = model->make_workspace();
  FilmKinematics k = state(s, 0.6, 1.0);
  model->compute(k, *warm);
  const int cold_sweeps = reynolds_solve_stats(*warm).iterations;
  k.eccentricity *= 1.001;
  const FilmLoads a = model->compute(k, *warm);
  const int warm_sweeps = reynolds_solve_stats(*warm).iterations;
  auto cold = model->make_workspace();
  const FilmLoads b = model->compute(k, *cold);
  EXPECT_LT(warm_sweeps, cold_sweeps);
  // Default tolerance 1e-8: each field is within a few 1e-8 of the pressure scale.
  EXPECT_LT((a.force_on_inner - b.force_on_inner).norm(), 1e-6 * b.force_on_inner.norm());
}

// A central-difference column (film_coefficients' pattern: u + h, then u - h): the second
// point starts from the fit 2 p(u) - p(u + h) (field_history.h), O(h^2) from its
// solution, and still converges to the cold answer. Squeeze velocity steps of the size
// Bearing::coefficients takes (1e-4 c Omega), at a cavitated smooth-law state.
TEST(FilmReynoldsSolver, SecondPointOfACentralDifferenceStartsFromTheFit) {
  const FilmSpec s = film(CavitationKind::kSmooth);
  auto model = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor});
  auto ws = model->make_workspace();
  const FilmKinematics k = state(s, 0.8, 1.0);
  const Eigen::Vector2d step(1e-4 * s.clearance * k.omega_inner, 0.0);
  model->compute(k, *ws);
  FilmKinematics plus = k, minus = k;
  plus.eccentricity_rate += step;
  minus.eccentricity_rate -= step;
  model->compute(plus, *ws);
  const int plus_sweeps = reynolds_solve_stats(*ws).iterations;
  const FilmLoads fitted = model->compute(minus, *ws);
  const int minus_sweeps = reynolds_solve_stats(*ws).iterations;
  auto cold = model->make_workspace();
  const FilmLoads reference = model->compute(minus, *cold);
  EXPECT_LT(minus_sweeps, plus_sweeps / 2) << plus_sweeps;
  // Both within a few 1e-8 of the pressure scale of their solution (default tolerance).
  EXPECT_LT((fitted.force_on_inner - reference.force_on_inner).norm(),
            1e-6 * reference.force_on_inner.norm());
}

// Concentric journal, bore at rest: no pressure, Petroff's torque -2 pi eta omega R^3 L / c
// (Hamrock et al., Fundamentals of Fluid Film Lubrication, Ch. 8, Petroff's equation) on
// the journal and its opposite on the bore; the discrete shear sum is exact for constant h.
// A concentric film at rest has no pressure at all: every solver and cavitation law must
// report convergence (the field scale has a floor) with zero force, not fail. This is the
// start state of every equilibrium search.
TEST(FilmReynoldsSolver, ConcentricFilmWithoutPressureConverges) {
  for (const CavitationKind cav :
       {CavitationKind::kGumbel, CavitationKind::kReynolds, CavitationKind::kSmooth}) {
    for (const ReynoldsSolverKind solver : {ReynoldsSolverKind::kPsor, ReynoldsSolverKind::kKlu}) {
      const FilmSpec s = film(cav);
      auto model = make_reynolds_film(s, {.solver = solver});
      auto ws = model->make_workspace();
      FilmKinematics k;
      k.omega_inner = 1000.0;  // concentric: the wedge term vanishes, p = ambient everywhere
      const FilmLoads loads = model->compute(k, *ws);
      EXPECT_NEAR(loads.force_on_inner.norm(), 0.0, 1e-9) << static_cast<int>(cav);
    }
  }
}

TEST(FilmReynoldsLoads, ConcentricTorqueIsPetroff) {
  const FilmSpec s = film();
  auto model = make_reynolds_film(s);
  auto ws = model->make_workspace();
  FilmKinematics k;
  k.omega_inner = 1000.0;
  const FilmLoads l = model->compute(k, *ws);
  const double petroff = -2 * kPi * s.viscosity * 1000.0 * std::pow(s.radius, 3) * s.length /
                         s.clearance;
  EXPECT_NEAR(l.torque_on_inner, petroff, 1e-12 * std::abs(petroff));
  EXPECT_NEAR(l.torque_on_outer, -petroff, 1e-12 * std::abs(petroff));
  EXPECT_LT(l.force_on_inner.norm(), 1e-9);
}

// Angular momentum of the film about the bore centre: M_inner + M_outer = -(e x F).
TEST(FilmReynoldsLoads, TorquesBalanceTheOffsetForce) {
  const FilmSpec s = film(CavitationKind::kGumbel);
  auto model = make_reynolds_film(s);
  auto ws = model->make_workspace();
  const FilmKinematics k = state(s, 0.7, 0.8);
  const FilmLoads l = model->compute(k, *ws);
  const double e_cross_f = k.eccentricity.x() * l.force_on_inner.y() -
                           k.eccentricity.y() * l.force_on_inner.x();
  EXPECT_NEAR(l.torque_on_inner + l.torque_on_outer, -e_cross_f, 1e-9 * std::abs(e_cross_f));
}

TEST(FilmReynoldsLoads, FieldAndBookkeeping) {
  const FilmSpec s = film(CavitationKind::kGumbel);
  auto model = make_reynolds_film(s);
  auto ws = model->make_workspace();
  const FilmKinematics k = state(s, 0.5, 0.0);
  const FilmLoads l = model->compute(k, *ws);
  const Eigen::MatrixXd& p = reynolds_pressure(*ws);
  ASSERT_EQ(p.rows(), s.n_phi);
  ASSERT_EQ(p.cols(), s.n_x);
  EXPECT_DOUBLE_EQ(p.maxCoeff(), l.max_pressure);
  EXPECT_GE(p.minCoeff(), s.cavitation_pressure);  // gumbel clips
  EXPECT_NEAR(l.min_thickness, 0.5 * s.clearance, 1e-15);
  EXPECT_NEAR(l.eccentricity_ratio, 0.5, 1e-12);
  EXPECT_EQ(reynolds_phi_nodes(s).size(), s.n_phi);
  EXPECT_NEAR(reynolds_x_nodes(s)[0], -0.5 * s.length + s.length / (s.n_x + 1), 1e-15);
  class Other : public FilmWorkspace {} other;
  EXPECT_THROW(reynolds_pressure(other), std::invalid_argument);
}

// Smooth cavitation tends to Swift-Stieber as its width delta -> 0: pressures dip below
// p_cav by at most delta on cavitated nodes (the C2 polynomial cut-off of
// reynolds_cavitation.h), so the force difference must fall with delta (about linearly,
// measured ratio 0.01 for a 100x narrower width): below 2 % at the default width (1e-4 of
// the pressure scale) and at least twentyfold smaller at 1e-6 (a sqrt(delta) law, ratio
// 0.1, fails this).
TEST(FilmReynoldsLoads, SmoothCutOffTendsToSwiftStieber) {
  const FilmSpec r = film(CavitationKind::kReynolds), sm = film(CavitationKind::kSmooth);
  auto a = make_reynolds_film(r);
  auto b = make_reynolds_film(sm);
  auto c = make_reynolds_film(sm, {.smooth_width = 1e-6});
  auto wa = a->make_workspace();
  auto wb = b->make_workspace();
  auto wc = c->make_workspace();
  for (double eps : {0.2, 0.6, 0.9}) {
    const FilmKinematics k = state(r, eps, 0.3);
    const Eigen::Vector2d fa = a->compute(k, *wa).force_on_inner;
    const double d_default = (b->compute(k, *wb).force_on_inner - fa).norm() / fa.norm();
    const double d_narrow = (c->compute(k, *wc).force_on_inner - fa).norm() / fa.norm();
    EXPECT_LT(d_default, 0.02) << "eps " << eps;
    EXPECT_LT(d_narrow, 0.05 * d_default) << "eps " << eps;
  }
}

// The point of the smooth law: the force is C^1 in the state. Along a fine path in eps
// (step 6.25e-5), Swift-Stieber's force has a kink wherever a node enters or leaves the
// cavitated set: a slope jump J gives a second difference ~J d_eps against F'' d_eps^2
// elsewhere, a spike growing like 1/d_eps (measured 2.9x, 6.5x the median at 400, 800
// steps). The smooth law's second differences stay uniform (measured 1.13x at both).
double second_difference_spread(CavitationKind cav) {
  const FilmSpec s = film(cav);
  auto model = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor, .tolerance = 1e-12});
  auto ws = model->make_workspace();
  std::vector<double> f;
  const int n = 800;
  for (int i = 0; i <= n; ++i) {
    FilmKinematics k;
    k.omega_inner = 1000.0;
    const double eps = 0.5 + 0.05 * i / n;
    k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
    f.push_back(model->compute(k, *ws).force_on_inner.y());
  }
  std::vector<double> d2;
  for (int i = 1; i < n; ++i) d2.push_back(std::abs(f[i + 1] - 2 * f[i] + f[i - 1]));
  std::sort(d2.begin(), d2.end());
  return d2.back() / d2[d2.size() / 2];
}

TEST(FilmReynoldsLoads, SmoothCutOffRemovesTheKinks) {
  EXPECT_GT(second_difference_spread(CavitationKind::kReynolds), 3.0);
  EXPECT_LT(second_difference_spread(CavitationKind::kSmooth), 1.5);
}

TEST(FilmReynoldsErrors, NonConvergenceNamesTheState) {
  const FilmSpec s = film(CavitationKind::kReynolds);
  auto model = make_reynolds_film(
      s, {.solver = ReynoldsSolverKind::kPsor, .max_sweeps = 1, .max_iterations = 1});
  auto ws = model->make_workspace();
  try {
    model->compute(state(s, 0.8, 0.0), *ws);
    FAIL() << "expected ReynoldsConvergenceError";
  } catch (const ReynoldsConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("eccentricity ratio 0.8"), std::string::npos)
        << e.what();
  }
}

TEST(FilmReynoldsErrors, ClosedFilmThrows) {
  const FilmSpec s = film();
  auto model = make_reynolds_film(s);
  auto ws = model->make_workspace();
  EXPECT_THROW(model->compute(state(s, 1.01, 0.0), *ws), FilmClosedError);
}

TEST(FilmReynoldsErrors, BadInputNamesTheField) {
  auto expect_message = [](FilmSpec s, const std::string& field) {
    try {
      make_reynolds_film(s);
      ADD_FAILURE() << "expected std::invalid_argument for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  FilmSpec s = film();
  s.n_phi = 47;
  expect_message(s, "n_phi");
  s = film();
  s.n_x = 1;
  expect_message(s, "n_x");
  s = film();
  s.supply = {SupplyZoneSpec{1.0, 0.5, -0.001, 0.001, 1e5}};
  expect_message(s, "supply[0].phi_to");
  s = film();
  s.supply = {SupplyZoneSpec{0.5, 1.0, -0.001, 0.02, 1e5}};
  expect_message(s, "supply[0].x_to");
  s = film();
  s.ambient_pressure = -1.0;
  expect_message(s, "ambient_pressure");
}

}  // namespace
}  // namespace whirl
