// Single-film static equilibrium (damped Newton in a trust region, continuation over speeds
// and in the load, acceptance at the film's accuracy) and finite-difference coefficients.
#include "stability/bearing_analysis.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "film/film_accuracy.h"
#include "film/film_geometry.h"
#include "stability/load_continuation.h"

namespace whirl {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Problem {
  const FilmModel& film;
  FilmWorkspace* ws;
  double clearance;
  double omega;        // journal speed, rad/s
  double load;         // N, at this level of the load continuation
  Eigen::Vector2d direction;  // unit
};

FilmKinematics static_state(const Problem& p, const Eigen::Vector2d& x) {
  FilmKinematics k;
  k.eccentricity = x * p.clearance;
  k.omega_inner = p.omega;
  return k;
}

struct Residual {
  Eigen::Vector2d r;     // (F_film(x c) + W d) / W
  double min_thickness;  // m
  double max_pressure;   // Pa, absolute
};

// Dimensionless residual at x = e / c; nullopt where the film closes.
std::optional<Residual> residual(const Problem& p, const Eigen::Vector2d& x) {
  try {
    const FilmLoads loads = p.film.compute(static_state(p, x), *p.ws);
    return Residual{loads.force_on_inner / p.load + p.direction, loads.min_thickness,
                    loads.max_pressure};
  } catch (const FilmClosedError&) {
    return std::nullopt;
  }
}

// The force residual, relative to the load, that the film cannot resolve at x: the larger
// of the force of its solve tolerance applied at every node (tol max|p - p_amb| over the
// whole film area) and twice the gap between the warm-started solve and a solve from a
// fresh workspace, where a cavitating film's free boundary may settle a cell apart
// (docs/numerics.md, "Equilibrium acceptance").
double film_accuracy(const Problem& p, const Eigen::Vector2d& x, const Residual& warm) {
  double accuracy = film_tolerance_force(p.film, warm.max_pressure) / p.load;
  const std::unique_ptr<FilmWorkspace> fresh = p.film.make_workspace();
  Problem cold = p;
  cold.ws = fresh.get();
  if (const std::optional<Residual> rc = residual(cold, x))
    accuracy = std::max(accuracy, 2.0 * (rc->r - warm.r).norm());
  return accuracy;
}

// A residual within the film's accuracy is accepted only below this (relative to the load):
// a film that cannot resolve its force better is reported, not trusted.
constexpr double kAccuracyLimit = 1e-6;
// Newton steps are capped at this length in x = e / c (a trust region: the force is far
// from linear over a larger move, and the line search then starts from a sensible step).
constexpr double kMaxStep = 0.25;

struct NewtonOutcome {
  bool converged = false;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double residual_norm = std::numeric_limits<double>::infinity();
  double accuracy = 0.0;       // film_accuracy() at x; 0 where it was not needed
  double min_thickness = 0.0;  // m, at x
  int iterations = 0;
  std::string reason;  // why it did not converge
};

// Newton on r(x) = 0 with the Jacobian by central differences (r' = -K c / W), the step
// capped at kMaxStep and a backtracking line search on |r|; a trial point where the film
// closes is a failed step, so iterates stay inside the (possibly lobed) clearance.
// Converged at |r| <= tolerance, or at |r| <= the film's accuracy (at most kAccuracyLimit)
// once Newton no longer halves |r| per step (the film's noise, not Newton, decides there).
NewtonOutcome newton(const Problem& p, Eigen::Vector2d x, const BearingAnalysisOptions& o) {
  NewtonOutcome out;
  out.x = x;
  std::optional<Residual> r = residual(p, x);
  if (!r) {
    out.reason = "the film closes at the starting point";
    return out;
  }
  double previous = std::numeric_limits<double>::infinity();
  std::optional<double> accuracy;  // film_accuracy() at the current x, once it was needed
  const auto accuracy_here = [&] {
    if (!accuracy) accuracy = film_accuracy(p, x, *r);
    return *accuracy;
  };
  const auto at_accuracy = [&](double norm) {
    if (norm > kAccuracyLimit) return false;
    out.accuracy = accuracy_here();
    return norm <= out.accuracy;
  };
  for (int it = 0;; ++it) {
    const double norm = r->r.norm();
    out.x = x;
    out.residual_norm = norm;
    out.min_thickness = r->min_thickness;
    out.iterations = it;
    out.converged = norm <= o.tolerance || (norm > 0.5 * previous && at_accuracy(norm));
    if (out.converged) return out;
    if (it == o.max_iterations) {
      out.reason = fmt::format("Newton did not converge in {} iterations", o.max_iterations);
      return out;
    }
    previous = norm;
    FilmCoefficients fc;
    try {
      fc = film_coefficients(p.film, *p.ws, static_state(p, x), o.step_fraction);
    } catch (const FilmClosedError& e) {  // defensive: the steps are < 0.1 of the thinnest film
      out.reason = fmt::format("a difference step of the film's stiffness closes it ({})", e.what());
      return out;
    }
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(-fc.stiffness * p.clearance / p.load);
    if (!lu.isInvertible()) {
      out.reason = "the film's stiffness matrix is singular";
      return out;
    }
    Eigen::Vector2d dx = -lu.solve(r->r);
    if (dx.norm() > kMaxStep) dx *= kMaxStep / dx.norm();
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-6 && !accepted; lambda *= 0.5) {
      const Eigen::Vector2d trial = x + lambda * dx;
      const std::optional<Residual> rt = residual(p, trial);
      if (rt && rt->r.norm() < (1.0 - 1e-4 * lambda) * norm) {
        x = trial;
        r = rt;
        accuracy.reset();
        accepted = true;
      }
    }
    if (!accepted) {
      out.iterations = it + 1;
      out.converged = at_accuracy(norm);
      if (out.converged) return out;
      out.accuracy = accuracy_here();
      out.reason =
          norm <= out.accuracy
              ? fmt::format("the film resolves its force only to {:.3g} of the load here, above "
                            "the {:g} an equilibrium is accepted at",
                            out.accuracy, kAccuracyLimit)
              : fmt::format("no damped Newton step reduces the force residual {:.3g} of the "
                            "load, above the film's accuracy {:.3g} there",
                            norm, out.accuracy);
      return out;
    }
  }
}

// The equilibrium at the full load: from `last` (continuation in speed), from the default
// start, then by the load continuation. When all fail, the outcome returned is the best
// iterate AT the full load (the continuation's last level resumed at the full load when
// that is better), with the reason of the attempt that got closest.
NewtonOutcome solve_point(const Problem& p, const std::optional<Eigen::Vector2d>& last,
                          const Eigen::Vector2d& default_start, const BearingAnalysisOptions& o,
                          int& iterations) {
  NewtonOutcome best;
  const auto keep = [&](NewtonOutcome out) {
    if (out.converged || out.residual_norm < best.residual_norm) best = std::move(out);
    return best.converged;
  };
  const auto attempt = [&](const Eigen::Vector2d& start) {
    NewtonOutcome out = newton(p, start, o);
    iterations += out.iterations;
    return keep(std::move(out));
  };
  if (last && attempt(*last)) return best;
  if (attempt(default_start)) return best;
  NewtonOutcome level;  // the last level the continuation tried
  const LoadContinuation ramp = continue_in_load(
      [&](double scale, const Eigen::VectorXd& start) {
        Problem at = p;
        at.load = p.load * scale;
        level = newton(at, start, o);
        iterations += level.iterations;
        return LoadLevel{level.converged, level.x, level.reason};
      },
      default_start);
  if (ramp.reached == 1.0) return level;
  NewtonOutcome resumed = newton(p, level.x, o);  // the ramp's last iterate, at the full load
  iterations += resumed.iterations;
  resumed.reason = fmt::format("{}; resumed at the full load: {}", ramp.failure, resumed.reason);
  keep(std::move(resumed));
  return best;
}

double attitude_angle_deg(const Eigen::Vector2d& direction, const Eigen::Vector2d& e) {
  const double cross = direction.x() * e.y() - direction.y() * e.x();
  return std::atan2(cross, direction.dot(e)) * 180.0 / std::numbers::pi;
}

void check_options(const BearingAnalysisOptions& o) {
  if (o.speeds_hz.empty()) {
    throw std::invalid_argument("bearing analysis: speeds_hz is empty; expected >= 1 speed");
  }
  for (double s : o.speeds_hz) {
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw std::invalid_argument(
          fmt::format("bearing analysis: speed = {:g} Hz; expected a finite speed > 0", s));
    }
  }
  if (!(o.load > 0.0) || !std::isfinite(o.load)) {
    throw std::invalid_argument(
        fmt::format("bearing analysis: load = {:g} N; expected a finite load > 0", o.load));
  }
  if (!(o.load_direction.norm() > 0.0) || !o.load_direction.allFinite()) {
    throw std::invalid_argument(
        "bearing analysis: load_direction is zero or not finite; expected a direction (y, z)");
  }
  if (!(o.tolerance > 0.0) || !(o.step_fraction > 0.0 && o.step_fraction < 0.1) ||
      o.max_iterations < 1 ||
      !(o.max_eccentricity_ratio > 0.0 && o.max_eccentricity_ratio < 1.0)) {
    throw std::invalid_argument(fmt::format(
        "bearing analysis: tolerance = {:g}, step_fraction = {:g}, max_iterations = {}, "
        "max_eccentricity_ratio = {:g}; expected tolerance > 0, 0 < step_fraction < 0.1, "
        "max_iterations >= 1, 0 < max_eccentricity_ratio < 1",
        o.tolerance, o.step_fraction, o.max_iterations, o.max_eccentricity_ratio));
  }
}

}  // namespace

bool BearingAnalysisResult::all_converged() const {
  for (const BearingPoint& p : points) {
    if (p.status != BearingPointStatus::kConverged) return false;
  }
  return true;
}

FilmCoefficients film_coefficients(const FilmModel& film, FilmWorkspace& ws,
                                   const FilmKinematics& k, double step_fraction) {
  // The thinnest film: c - |e| when circular; a lobed film stays open at |e| >= c.
  const double gap = FilmGeometry(film.spec()).min_thickness(k);
  const double de = step_fraction * gap;
  const double omega = 0.5 * std::abs(k.omega_inner + k.omega_outer);
  const double dv = de * std::max(omega, 1.0);
  FilmCoefficients out;
  for (int j = 0; j < 2; ++j) {
    FilmKinematics plus = k, minus = k;
    plus.eccentricity[j] += de;
    minus.eccentricity[j] -= de;
    out.stiffness.col(j) =
        -(film.compute(plus, ws).force_on_inner - film.compute(minus, ws).force_on_inner) /
        (2.0 * de);
    plus = k;
    minus = k;
    plus.eccentricity_rate[j] += dv;
    minus.eccentricity_rate[j] -= dv;
    out.damping.col(j) =
        -(film.compute(plus, ws).force_on_inner - film.compute(minus, ws).force_on_inner) /
        (2.0 * dv);
  }
  return out;
}

BearingAnalysisResult analyze_bearing(const FilmModel& film,
                                      const BearingAnalysisOptions& options) {
  check_options(options);
  const FilmSpec& spec = film.spec();
  const std::unique_ptr<FilmWorkspace> ws = film.make_workspace();
  const Eigen::Vector2d direction = options.load_direction.normalized();
  // Default start: half the clearance, 45 deg from the load line in the sense of rotation
  // (between the light-load attitude of ~90 deg and the heavy-load one of ~0).
  const Eigen::Vector2d default_start =
      0.5 * Eigen::Vector2d(direction.x() - direction.y(), direction.y() + direction.x()) /
      std::sqrt(2.0);

  BearingAnalysisResult result;
  std::optional<Eigen::Vector2d> last;
  for (double speed_hz : options.speeds_hz) {
    BearingPoint point;
    point.speed_hz = speed_hz;
    point.load_n = options.load;
    const Problem problem{film, ws.get(), spec.clearance, kTwoPi * speed_hz, options.load,
                          direction};
    const NewtonOutcome outcome =
        solve_point(problem, last, default_start, options, point.iterations);
    point.force_residual = outcome.residual_norm;

    // Near-contact test on the thinnest film: eps >= max_eccentricity_ratio when circular.
    const double eps = outcome.x.norm();
    const double h_limit = (1.0 - options.max_eccentricity_ratio) * spec.clearance;
    if (!outcome.converged) {
      const bool at_wall = outcome.min_thickness <= h_limit;
      point.status =
          at_wall ? BearingPointStatus::kEccentricityLimit : BearingPointStatus::kNotConverged;
      point.message = fmt::format(
          "speed {:g} Hz, load {:g} N: no static equilibrium found ({}{}); best iterate at "
          "{:g} N: eccentricity ratio {:.6f}, attitude angle {:.3f} deg, minimum film {:.3g} "
          "m, force residual {:.3g} of the load",
          speed_hz, options.load, outcome.reason,
          at_wall ? "; the journal runs to the wall: load too high for this speed" : "",
          options.load, eps, attitude_angle_deg(direction, outcome.x), outcome.min_thickness,
          outcome.residual_norm);
      result.points.push_back(point);
      continue;
    }
    if (outcome.min_thickness <= h_limit) {
      point.status = BearingPointStatus::kEccentricityLimit;
      point.message = fmt::format(
          "speed {:g} Hz, load {:g} N: equilibrium at eccentricity ratio {:.6f}, minimum film "
          "{:.3g} m <= {:.3g} m = (1 - {:g}) c",
          speed_hz, options.load, eps, outcome.min_thickness, h_limit,
          options.max_eccentricity_ratio);
      result.points.push_back(point);
      continue;
    }

    last = outcome.x;
    const FilmKinematics k = static_state(problem, outcome.x);
    const FilmLoads loads = film.compute(k, *ws);
    point.status = BearingPointStatus::kConverged;
    point.eccentricity = k.eccentricity;
    point.eccentricity_ratio = eps;
    point.attitude_angle_deg = attitude_angle_deg(direction, k.eccentricity);
    const double r_over_c = spec.radius / spec.clearance;
    point.sommerfeld_number = spec.viscosity * speed_hz * spec.length * 2.0 * spec.radius /
                              options.load * r_over_c * r_over_c;
    point.max_pressure_pa = loads.max_pressure;
    point.min_thickness_m = loads.min_thickness;
    point.friction_torque_nm = loads.torque_on_inner;
    if (options.coefficients) {
      try {
        const FilmCoefficients fc = film_coefficients(film, *ws, k, options.step_fraction);
        point.stiffness = fc.stiffness;
        point.damping = fc.damping;
      } catch (const FilmClosedError& e) {
        point.status = BearingPointStatus::kEccentricityLimit;
        point.message = fmt::format(
            "speed {:g} Hz, load {:g} N: equilibrium at eccentricity ratio {:.6f}, but a "
            "difference step of the coefficients closes the film ({})",
            speed_hz, options.load, eps, e.what());
      }
    }
    result.points.push_back(point);
  }
  return result;
}

}  // namespace whirl
