// ReynoldsFilm: finite-length Reynolds film model (reynolds_film.h).
#include "film/reynolds_film.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "film/field_history.h"
#include "film/film_geometry.h"
#include "film/reynolds_cavitation.h"
#include "film/reynolds_grid.h"
#include "film/reynolds_klu_solver.h"
#include "film/reynolds_psor_solver.h"

namespace whirl {

namespace {

const char* solver_name(ReynoldsSolverKind k) {
  switch (k) {
    case ReynoldsSolverKind::kAuto:
      return "auto";
    case ReynoldsSolverKind::kPsor:
      return "projected SOR";
    case ReynoldsSolverKind::kKlu:
      return "KLU";
  }
  return "?";
}

const char* cavitation_name(CavitationKind k) {
  switch (k) {
    case CavitationKind::kGumbel:
      return "gumbel";
    case CavitationKind::kReynolds:
      return "reynolds";
    case CavitationKind::kSmooth:
      return "smooth";
  }
  return "?";
}

class ReynoldsWorkspace final : public FilmWorkspace {
 public:
  ReynoldsWorkspace(const ReynoldsGrid& grid, double relaxation)
      : grid(grid), psor(grid, relaxation), field(grid.n_phi(), grid.n_x()) {}
  const ReynoldsGrid& grid;
  ReynoldsColumns columns;
  // The node angles of the last state, made on demand (reynolds_field_phi()).
  mutable Eigen::VectorXd phi;
  mutable bool phi_current = false;
  ReynoldsStencil stencil;
  Eigen::VectorXd p;  // natural order, the solver's last iterate
  bool warm = false;
  FieldHistory history;  // the converged fields behind p, for the next start
  ReynoldsPsorSolver psor;
  std::unique_ptr<ReynoldsKluSolver> klu;  // made on first use
  Eigen::MatrixXd field;                   // pressure of the loads, n_phi x n_x
  Eigen::ArrayXd column_sum;               // loads(): per column, sum over x of p - p_amb
  ReynoldsSolveStats stats;
};

class ReynoldsFilm final : public FilmModel {
 public:
  ReynoldsFilm(const FilmSpec& spec, const ReynoldsOptions& options)
      : spec_(spec), options_(options), geometry_(spec), grid_(spec, geometry_) {
    if (!(spec.ambient_pressure >= spec.cavitation_pressure)) {
      throw std::invalid_argument(fmt::format(
          "film: ambient_pressure = {:g} Pa; expected >= cavitation_pressure = {:g} Pa",
          spec.ambient_pressure, spec.cavitation_pressure));
    }
    if (!(options.tolerance > 0.0) || options.max_sweeps < 1 || options.max_iterations < 1 ||
        !(options.smooth_width > 0.0) ||
        !(options.relaxation == 0.0 || (options.relaxation > 0.0 && options.relaxation < 2.0))) {
      throw std::invalid_argument(
          "reynolds film options: expected tolerance > 0, max_sweeps >= 1, "
          "max_iterations >= 1, smooth_width > 0, relaxation 0 (auto) or in (0, 2)");
    }
  }

  FilmLoads compute(const FilmKinematics& k, FilmWorkspace& base) const override {
    auto* ws = dynamic_cast<ReynoldsWorkspace*>(&base);
    if (!ws) throw std::invalid_argument("reynolds film: workspace of another film model");
    check_finite(k);
    const ThicknessMinimum h_min = geometry_.check_open(k);
    grid_.evaluate_columns(k, ws->columns);
    ws->phi_current = false;
    grid_.assemble(k, ws->columns, ws->stencil);
    solve(k, *ws);
    return loads(k, *ws, h_min.thickness);
  }

  std::unique_ptr<FilmWorkspace> make_workspace() const override {
    return std::make_unique<ReynoldsWorkspace>(grid_, options_.relaxation);
  }
  const FilmSpec& spec() const override { return spec_; }
  double solve_tolerance() const override { return options_.tolerance; }

 private:
  void check_finite(const FilmKinematics& k) const {
    const bool ok = k.eccentricity.allFinite() && k.eccentricity_rate.allFinite() &&
                    std::isfinite(k.omega_inner) && std::isfinite(k.omega_outer) &&
                    std::isfinite(k.angle_inner) && std::isfinite(k.angle_outer);
    if (!ok) throw std::invalid_argument("reynolds film: non-finite kinematic state");
  }

  // The speeds that drive the field: the wedge speed, the squeeze rate 2|e'|/c and the
  // profile's squeeze 2 n a omega_s (rad/s), and Omega_eff combining them.
  struct DrivingSpeeds {
    double wedge, squeeze_y, squeeze_z, profile, effective;
  };
  DrivingSpeeds driving_speeds(const FilmKinematics& k) const {
    const double c = geometry_.nominal_clearance();
    DrivingSpeeds s{k.omega_inner + k.omega_outer, 2.0 * k.eccentricity_rate.x() / c,
                    2.0 * k.eccentricity_rate.y() / c, 0.0, 0.0};
    if (spec_.profile) {
      s.profile = 2.0 * spec_.profile->lobes * spec_.profile->amplitude * geometry_.profile_speed(k);
    }
    s.effective = std::sqrt(s.wedge * s.wedge + s.squeeze_y * s.squeeze_y +
                            s.squeeze_z * s.squeeze_z + s.profile * s.profile);
    return s;
  }

  // Pressure scale 6 eta (R/c)^2 Omega_eff of the state.
  double pressure_scale(const DrivingSpeeds& s) const {
    const double c = geometry_.nominal_clearance(), r = geometry_.radius();
    return 6.0 * spec_.viscosity * (r / c) * (r / c) * s.effective;
  }

  // The state in the units of field_history.h: a unit step changes the field by about its
  // scale. The field is about p_amb + Omega_eff f(shape): the shape by the speeds' ratios,
  // the size by log Omega_eff (asinh(Omega_eff / 1 rad/s), the same above a few rad/s and
  // finite at rest). Up to O(c/R): the grid's wedge term weighs the surface speeds by
  // their radii.
  FieldHistory::State history_state(const FilmKinematics& k, const DrivingSpeeds& s) const {
    const double per_speed = s.effective > 0.0 ? 1.0 / s.effective : 0.0;
    const double lobe_angle =
        spec_.profile ? spec_.profile->lobes * spec_.profile->amplitude * geometry_.profile_angle(k) : 0.0;
    FieldHistory::State u;
    u << k.eccentricity / geometry_.nominal_clearance(), s.squeeze_y * per_speed,
        s.squeeze_z * per_speed, s.wedge * per_speed, lobe_angle, s.profile * per_speed,
        std::asinh(s.effective);
    return u;
  }

  void solve(const FilmKinematics& k, ReynoldsWorkspace& ws) const {
    const DrivingSpeeds speeds = driving_speeds(k);
    // 1 Pa keeps the smooth cut-off defined at rest (where the field is uniform anyway).
    const CavitationLaw law{spec_.cavitation, spec_.cavitation_pressure,
                            options_.smooth_width * pressure_scale(speeds) + 1.0};
    const int n = static_cast<int>(grid_.size());
    const bool had_field = ws.warm;
    const FieldHistory::State u = history_state(k, speeds);
    if (!ws.warm) {
      ws.p = Eigen::VectorXd::Constant(n, spec_.ambient_pressure);
      ws.history.clear();
    } else {
      ws.history.predict(u, ws.p);
    }
    for (int i : grid_.dirichlet_nodes()) ws.p[i] = grid_.dirichlet_value(i);

    ws.stats = {};
    const ReynoldsSolverKind kind =
        options_.solver == ReynoldsSolverKind::kAuto ? auto_solver() : options_.solver;
    const double p_ref = spec_.ambient_pressure;
    ws.warm = false;  // until this solve succeeds
    if (kind == ReynoldsSolverKind::kPsor) {
      const int sweeps =
          ws.psor.solve(ws.stencil, law, p_ref, options_.tolerance, options_.max_sweeps, ws.p);
      ws.stats.iterations = sweeps;
      if (sweeps > 0) {
        ws.warm = true;
        ws.history.add(u, ws.p);
        return;
      }
      ws.stats.fell_back = true;
    }
    if (!ws.klu) ws.klu = std::make_unique<ReynoldsKluSolver>(grid_);
    ws.stats.solver = ReynoldsSolverKind::kKlu;
    const bool warm = had_field && !ws.stats.fell_back;
    // A singular factorization is numerical trouble of this state (e.g. a clearance so small
    // that h^3 underflows), reported as a failed solve with the state, not as an internal error.
    const auto failure = [&](const std::string& why) {
      return ReynoldsConvergenceError(fmt::format(
          "reynolds film: pressure solve {} ({}{}, cavitation {}, {} grid {}x{}, clearance {:.6g} m) "
          "at e = ({:.6g}, {:.6g}) m (eccentricity ratio {:.6g}), e' = ({:.6g}, {:.6g}) m/s, "
          "omega_inner = {:.6g} rad/s, omega_outer = {:.6g} rad/s",
          why, solver_name(ReynoldsSolverKind::kKlu), ws.stats.fell_back ? " after projected SOR failed" : "",
          cavitation_name(spec_.cavitation), spec_.phi_grid == PhiGridKind::kGap ? "gap" : "uniform",
          spec_.n_phi, spec_.n_x, geometry_.nominal_clearance(), k.eccentricity.x(), k.eccentricity.y(),
          geometry_.eccentricity_ratio(k), k.eccentricity_rate.x(), k.eccentricity_rate.y(), k.omega_inner,
          k.omega_outer));
    };
    int its = -1;
    try {
      its = ws.klu->solve(ws.stencil, law, p_ref, options_.tolerance, options_.max_iterations, warm, ws.p);
    } catch (const std::runtime_error& e) {
      std::string why = e.what();  // "reynolds film: KLU factorization failed (...)"
      if (why.starts_with("reynolds film: ")) why.erase(0, 15);
      throw failure(why);
    }
    ws.stats.iterations = its;
    if (its < 0 || !ws.p.allFinite()) throw failure("did not converge");
    ws.warm = true;
    ws.history.add(u, ws.p);
  }

  // Warm projected SOR is faster than KLU on every grid benchmarked, so KLU is the fallback
  // only (docs/numerics.md, "Reynolds solver: projected SOR, KLU as fallback").
  ReynoldsSolverKind auto_solver() const { return ReynoldsSolverKind::kPsor; }

  // Eq. (10) for the force and eq. (9) for the torques, with
  // int h dp/dphi dphi = -int p dh/dphi dphi (periodic), which needs no one-sided
  // differences at supply zones or cavitation boundaries.
  FilmLoads loads(const FilmKinematics& k, ReynoldsWorkspace& ws, double h_min) const {
    const int np = grid_.n_phi(), nx = grid_.n_x();
    const double r = geometry_.radius(), eta = spec_.viscosity;
    const double da = grid_.dphi() * grid_.dx();
    const double p_amb = spec_.ambient_pressure, p_cav = spec_.cavitation_pressure;
    const bool clip = spec_.cavitation == CavitationKind::kGumbel;
    const ReynoldsColumns& c = ws.columns;
    // The field has the layout of p (unknown j + n_phi k): row by row, unit stride.
    ws.field = Eigen::Map<const Eigen::MatrixXd>(ws.p.data(), np, nx);
    if (clip) ws.field = ws.field.cwiseMax(p_cav);
    const double p_max = std::max(p_amb, ws.field.maxCoeff());
    // Sums over x of p - p_ambient (the uniform ambient pressure has no resultant).
    ws.column_sum.setZero(np);
    for (int kk = 0; kk < nx; ++kk) ws.column_sum += ws.field.col(kk).array() - p_amb;
    double fy = 0.0, fz = 0.0, pressure_torque = 0.0, shear = 0.0;
    for (int j = 0; j < np; ++j) {
      const double column = ws.column_sum[j];
      // Quadrature weights phi'(xi_j) dxi (dxi in da): the periodic trapezoid rule in xi.
      const double m = c.metric[j];
      fy += m * column * c.cos_phi[j];
      fz += m * column * c.sin_phi[j];
      pressure_torque += m * column * c.dh[j];
      shear += m * (c.u_out[j] - c.u_in[j]) / c.h[j];
    }
    FilmLoads out;
    out.force_on_inner = Eigen::Vector2d(-r * da * fy, -r * da * fz);
    const double m_shear = eta * r * r * shear * grid_.dphi() * spec_.length;
    const double m_pressure = 0.5 * r * pressure_torque * da;
    out.torque_on_inner = m_shear + m_pressure;
    out.torque_on_outer = -m_shear + m_pressure;
    out.max_pressure = p_max;
    out.min_thickness = h_min;
    out.eccentricity_ratio = geometry_.eccentricity_ratio(k);
    return out;
  }

  FilmSpec spec_;
  ReynoldsOptions options_;
  FilmGeometry geometry_;
  ReynoldsGrid grid_;
};

const ReynoldsWorkspace& reynolds_workspace(const FilmWorkspace& ws) {
  const auto* r = dynamic_cast<const ReynoldsWorkspace*>(&ws);
  if (!r) throw std::invalid_argument("reynolds film: workspace of another film model");
  return *r;
}

}  // namespace

std::unique_ptr<FilmModel> make_reynolds_film(const FilmSpec& spec) {
  return make_reynolds_film(spec, ReynoldsOptions{});
}

std::unique_ptr<FilmModel> make_reynolds_film(const FilmSpec& spec,
                                              const ReynoldsOptions& options) {
  return std::make_unique<ReynoldsFilm>(spec, options);
}

Eigen::VectorXd reynolds_phi_nodes(const FilmSpec& spec) {
  const double d = 2.0 * std::numbers::pi / spec.n_phi;
  return Eigen::VectorXd::LinSpaced(spec.n_phi, 0.0, d * (spec.n_phi - 1));
}

Eigen::VectorXd reynolds_x_nodes(const FilmSpec& spec) {
  const double d = spec.length / (spec.n_x + 1);
  return Eigen::VectorXd::LinSpaced(spec.n_x, -0.5 * spec.length + d, 0.5 * spec.length - d);
}

const Eigen::MatrixXd& reynolds_pressure(const FilmWorkspace& ws) {
  return reynolds_workspace(ws).field;
}

const Eigen::VectorXd& reynolds_field_phi(const FilmWorkspace& ws) {
  const ReynoldsWorkspace& r = reynolds_workspace(ws);
  if (!r.phi_current) {
    r.phi = r.grid.node_angles(r.columns);
    r.phi_current = true;
  }
  return r.phi;
}

const ReynoldsSolveStats& reynolds_solve_stats(const FilmWorkspace& ws) {
  return reynolds_workspace(ws).stats;
}

}  // namespace whirl
