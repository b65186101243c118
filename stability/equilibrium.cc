// solve_equilibrium(): damped Newton in a trust region, accepted at the films' accuracy,
// with the shared load continuation (load_continuation.h) as the fallback (equilibrium.h).
#include "stability/equilibrium.h"

#include <fmt/format.h>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "film/film_model.h"
#include "film/reynolds_film.h"
#include "stability/load_continuation.h"

namespace whirl {
namespace {

// Trust region of a Newton step: bearing DOFs move at most this fraction of the bearing's
// smallest clearance, ring speeds at most this fraction of the shaft speed (film forces are
// far from linear over a larger move; the line search then starts from a sensible step).
constexpr double kMaxStep = 0.25;

class StaticProblem {
 public:
  StaticProblem(const Model& model, double omega, ModelWorkspace& ws)
      : model_(model), omega_(omega), ws_(ws), index_(model.num_positions, -1) {
    std::vector<bool> fixed(model.num_positions, false);
    for (int d : model.rotor.fixed_dofs) fixed[d] = true;
    for (int i = 0; i < model.num_positions; ++i)
      if (!fixed[i]) {
        index_[i] = static_cast<int>(free_.size());
        free_.push_back(i);
      }
    step_limit_.assign(free_.size(), std::numeric_limits<double>::infinity());
    for (const BearingPlacement& p : model.bearings) {
      const std::vector<double> c = p.bearing->clearances();
      if (c.empty()) continue;
      const double c_min = *std::min_element(c.begin(), c.end());
      length_ = std::min(length_, c_min);
      for (int d : p.dofs)
        if (index_[d] >= 0) step_limit_[index_[d]] = std::min(step_limit_[index_[d]], kMaxStep * c_min);
    }
  }
  // Displacement scale: the smallest film clearance (a micrometre without films).
  double length_scale() const { return length_ < kNoFilm ? length_ : 1e-6; }
  int num_free() const { return static_cast<int>(free_.size()); }
  double step_limit(int free_index) const { return step_limit_[free_index]; }  // m
  const std::string& ring_bearing_name(int ring) const {
    for (const BearingPlacement& p : model_.bearings)
      if (p.ring == ring) return p.bearing->name();
    throw std::logic_error("equilibrium: no bearing carries ring " + std::to_string(ring));
  }
  int size() const { return num_free() + model_.num_rings; }
  double omega() const { return omega_; }
  double speed_hz() const { return omega_ / (2.0 * std::numbers::pi); }

  ModelState state(const Eigen::VectorXd& x, const ModelState& base) const {
    ModelState s = base;
    s.q.setZero();
    for (int i = 0; i < num_free(); ++i) s.q(free_[i]) = x(i);
    s.v.setZero();
    s.ring_speed = x.tail(model_.num_rings);
    s.shaft_speed = omega_;
    return s;
  }

  // [F_b + scale F_g - K q on the free DOFs; ring torques]; throws FilmClosedError.
  Eigen::VectorXd residual(const ModelState& s, double scale) const {
    Eigen::VectorXd f = scale * model_.static_load - model_.stiffness * s.q;
    Eigen::VectorXd torque = Eigen::VectorXd::Zero(model_.num_rings);
    model_.add_bearing_loads(s, ws_, f, torque);
    Eigen::VectorXd r(size());
    for (int i = 0; i < num_free(); ++i) r(i) = f(free_[i]);
    r.tail(model_.num_rings) = torque;
    return r;
  }

  // What the bearings cannot resolve of each residual component (Bearing::resolution()),
  // absolute: N on the free DOFs, N m on the ring torques.
  Eigen::VectorXd resolution(const ModelState& s) const {
    Eigen::VectorXd acc = Eigen::VectorXd::Zero(size());
    for (size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      const BearingOutput out = p.bearing->resolution(input(p, s), *ws_.bearings[b]);
      for (size_t i = 0; i < p.dofs.size(); ++i)
        if (index_[p.dofs[i]] >= 0) acc(index_[p.dofs[i]]) += out.force(i);
      if (p.ring >= 0) acc(num_free() + p.ring) += out.ring_torque;
    }
    return acc;
  }

  // "; the most eccentric film at the iterate returned: bearing 'b', outer film, |e| / c =
  // 0.97" (a lobed film closes below 1), or "" where no film is open there.
  std::string most_eccentric_film(const ModelState& s) const {
    std::string where;
    double largest = -1.0;
    for (size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      const int films = static_cast<int>(p.bearing->clearances().size());
      try {
        const BearingOutput out = p.bearing->evaluate(input(p, s), *ws_.bearings[b]);
        for (int f = 0; f < films; ++f)
          if (out.eccentricity_ratio[f] > largest) {
            largest = out.eccentricity_ratio[f];
            where = fmt::format("bearing '{}'{}", p.bearing->name(),
                                films == 1 ? "" : (f == 0 ? ", inner film" : ", outer film"));
          }
      } catch (const std::runtime_error&) {  // closed or unsolvable there: the message says so
        return "";
      }
    }
    if (largest < 0.0) return "";
    return fmt::format("; the most eccentric film at the last iterate: {}, |e| / c = {:.4g} (a "
                       "lobed film closes below 1)", where, largest);
  }

  // d residual / d [q_free; w] = -(K + K_b) and the ring-speed columns -(-dF/dw).
  Eigen::SparseMatrix<double> jacobian(const ModelState& s) const {
    const int np = model_.num_positions;
    std::vector<Eigen::Triplet<double>> t;
    auto add = [&](int row, int col, double v) {  // full indices, ring unknowns at np + r
      const int r = row < np ? index_[row] : num_free() + (row - np);
      const int c = col < np ? index_[col] : num_free() + (col - np);
      if (r >= 0 && c >= 0) t.emplace_back(r, c, v);
    };
    for (int j = 0; j < model_.stiffness.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(model_.stiffness, j); it; ++it)
        add(static_cast<int>(it.row()), static_cast<int>(it.col()), -it.value());
    for (size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      const BearingCoefficients co = p.bearing->coefficients(input(p, s), *ws_.bearings[b]);
      std::vector<int> rows(p.dofs.begin(), p.dofs.end());
      if (p.ring >= 0) rows.push_back(np + p.ring);
      for (int i = 0; i < co.stiffness.rows(); ++i) {
        for (int j = 0; j < co.stiffness.cols(); ++j) add(rows[i], p.dofs[j], -co.stiffness(i, j));
        if (p.ring >= 0) add(rows[i], np + p.ring, -co.ring_speed(i));
      }
    }
    Eigen::SparseMatrix<double> j(size(), size());
    j.setFromTriplets(t.begin(), t.end());
    j.makeCompressed();
    return j;
  }

 private:
  BearingInput input(const BearingPlacement& p, const ModelState& s) const {
    BearingInput in;
    for (size_t i = 0; i < p.dofs.size(); ++i) in.position(i) = s.q(p.dofs[i]);
    if (p.ring >= 0) {
      in.ring_speed = s.ring_speed(p.ring);
      in.ring_angle = s.ring_angle(p.ring);
    }
    in.shaft_speed = omega_;
    in.shaft_angle = s.shaft_angle;
    return in;
  }

  const Model& model_;
  double omega_;
  ModelWorkspace& ws_;
  std::vector<int> index_;  // position -> free index or -1
  std::vector<int> free_;
  std::vector<double> step_limit_;  // per free DOF (trust region), m
  static constexpr double kNoFilm = 1e300;
  double length_ = kNoFilm;
};

// A stalled Newton is accepted at the films' accuracy only below this relative force
// residual and ring-speed step: a film that cannot resolve its force better is reported,
// not trusted.
constexpr double kAccuracyLimit = 1e-6;

struct NewtonOutcome {
  bool converged = false;
  std::string message;
};

// Step scale of the trust region: dx scaled so that no bearing DOF moves by more than its
// limit (kMaxStep of the bearing's smallest clearance) and no ring speed by more than
// kMaxStep of the shaft speed scale w_ref.
double trust_region_scale(const StaticProblem& p, const Eigen::VectorXd& dx, double w_ref) {
  double scale = 1.0;
  const int nf = p.num_free();
  for (int i = 0; i < nf; ++i)
    if (std::abs(dx(i)) * scale > p.step_limit(i)) scale = p.step_limit(i) / std::abs(dx(i));
  for (int i = nf; i < dx.size(); ++i)
    if (std::abs(dx(i)) * scale > kMaxStep * w_ref) scale = kMaxStep * w_ref / std::abs(dx(i));
  return scale;
}

// A Newton step that would change a ring's speed by more than the shaft speed comes from a
// nearly singular Jacobian: the torque and force balance of that ring is at (or past) a
// turning point in the shaft speed, below which no equilibrium with open films is near.
std::string turning_point(const StaticProblem& p, const Eigen::VectorXd& dx, double w_ref,
                          int nf) {
  for (int k = nf; k < dx.size(); ++k)
    if (std::abs(dx(k)) > w_ref)
      return fmt::format("; the Jacobian is nearly singular in the speed of the ring of bearing "
                         "'{}' (Newton would change it by more than the shaft speed): likely a "
                         "turning point of its torque and force balance, past which no "
                         "equilibrium with open films is near",
                         p.ring_bearing_name(k - nf));
  return "";
}

// Relative measures of a residual r (and of the Newton step dx on the ring speeds).
struct Scales {
  int nf;
  double f_ref;  // force, N
  double w_ref;  // ring speed, rad/s
  std::optional<Eigen::VectorXd> torque_ref;  // N m, per ring
  double norm(const Eigen::VectorXd& r) const {
    double n2 = r.head(nf).squaredNorm() / (f_ref * f_ref);
    if (torque_ref) n2 += r.tail(r.size() - nf).cwiseQuotient(*torque_ref).squaredNorm();
    return std::sqrt(n2);
  }
  double force(const Eigen::VectorXd& r) const {
    return nf > 0 ? r.head(nf).cwiseAbs().maxCoeff() / f_ref : 0.0;
  }
  double ring_step(const Eigen::VectorXd& dx) const {
    return dx.size() > nf ? dx.tail(dx.size() - nf).cwiseAbs().maxCoeff() / w_ref : 0.0;
  }
  // At least the outright tolerance of each component, in its own units.
  Eigen::VectorXd floor(int n, double tolerance) const {
    Eigen::VectorXd f = Eigen::VectorXd::Constant(n, tolerance * f_ref);
    if (torque_ref) f.tail(n - nf) = tolerance * *torque_ref;
    return f;
  }
};

// Newton at one load scale from x (updated in place), steps in the trust region and damped
// (halved until the residual decreases and no film closes). Converged at the outright
// tolerance, or, once no damped step reduces the residual, at the films' accuracy: every
// residual component within what the bearings resolve there (Bearing::resolution()), and the
// relative force residual and ring-speed step below kAccuracyLimit.
// Forces are measured against the larger of the applied load (f_static = |F_g|_inf of the
// full load) and the force of the stiffest free DOF displaced by one clearance, which also
// scales an unloaded problem.
NewtonOutcome newton(const StaticProblem& p, const ModelState& base, double scale,
                     double f_static, const EquilibriumOptions& o, Eigen::VectorXd& x,
                     EquilibriumResult& result) {
  Scales sc{p.num_free(), std::max(1e-300, scale * f_static), std::max(std::abs(p.omega()), 1.0),
            std::nullopt};
  const int nf = sc.nf;
  Eigen::VectorXd r;
  try {
    r = p.residual(p.state(x, base), scale);
  } catch (const FilmClosedError& e) {
    return {false, fmt::format("the starting point closes a film ({})", e.what())};
  }
  const auto at_accuracy = [&](double force_res, double ring_step) {
    if (force_res > kAccuracyLimit || ring_step > kAccuracyLimit) return false;
    const Eigen::VectorXd acc = p.resolution(p.state(x, base)) + sc.floor(r.size(), o.tolerance);
    return (r.cwiseAbs().array() <= acc.array()).all();
  };
  for (int it = 0; it < o.max_iterations; ++it) {
    ++result.iterations;
    const Eigen::SparseMatrix<double> j = p.jacobian(p.state(x, base));
    if (it == 0 && nf > 0)
      sc.f_ref = std::max(sc.f_ref, j.diagonal().head(nf).cwiseAbs().maxCoeff() * p.length_scale());
    if (!sc.torque_ref && r.size() > nf) {
      // Torque scale |dT/dw| Omega: the torque a ring-speed error of order Omega produces.
      sc.torque_ref = Eigen::VectorXd(r.size() - nf);
      for (int k = 0; k < r.size() - nf; ++k)
        (*sc.torque_ref)(k) = std::max(std::abs(j.coeff(nf + k, nf + k)) * sc.w_ref, 1e-300);
    }
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(j);
    if (lu.info() != Eigen::Success)
      return {false, "singular Jacobian (a free DOF without stiffness from structure or films)"};
    const Eigen::VectorXd newton_step = lu.solve(-r);
    const double force_res = sc.force(r), ring_step = sc.ring_step(newton_step), n0 = sc.norm(r);
    result.residual = force_res * sc.f_ref;
    if (force_res <= o.tolerance && ring_step <= o.tolerance) return {true, ""};
    const Eigen::VectorXd dx = newton_step * trust_region_scale(p, newton_step, sc.w_ref);
    bool accepted = false;
    std::string last_error;
    for (int h = 0; h <= o.max_halvings && !accepted; ++h) {
      const double alpha = std::ldexp(1.0, -h);
      const Eigen::VectorXd trial = x + alpha * dx;
      try {
        const Eigen::VectorXd rt = p.residual(p.state(trial, base), scale);
        if (sc.norm(rt) < (1.0 - 1e-4 * alpha) * n0) {
          x = trial;
          r = rt;
          accepted = true;
        }
      } catch (const FilmClosedError& e) {
        last_error = e.what();
      } catch (const ReynoldsConvergenceError& e) {  // a trial state the film cannot solve
        last_error = e.what();
      }
    }
    if (!accepted && at_accuracy(force_res, ring_step)) return {true, ""};
    if (!accepted)
      return {false, fmt::format("no damped Newton step reduced the residual at iteration {} "
                                 "(relative force residual {:g}, ring-speed step {:g} of the "
                                 "shaft speed, above the films' accuracy there{}{}{})",
                                 it + 1, force_res, ring_step, turning_point(p, newton_step, sc.w_ref, nf),
                                 last_error.empty() ? "" : "; ", last_error)};
  }
  result.residual = sc.force(r) * sc.f_ref;
  return {false, fmt::format("Newton did not converge in {} iterations (relative force "
                             "residual {:g})", o.max_iterations, sc.force(r))};
}

EquilibriumResult solve(const Model& model, double shaft_speed, ModelWorkspace& workspace,
                        const EquilibriumOptions& options, const ModelState* initial) {
  if (!(options.tolerance > 0.0) || options.max_iterations < 1 || options.max_halvings < 0)
    throw std::invalid_argument(
        "solve_equilibrium: options out of range; expected tolerance > 0, max_iterations >= 1, "
        "max_halvings >= 0");
  const StaticProblem p(model, shaft_speed, workspace);
  const ModelState base = initial ? *initial : model.rest_state();
  check_state_sizes(model, base, "solve_equilibrium: initial state");
  Eigen::VectorXd x0(p.size());
  {
    int i = 0;
    std::vector<bool> fixed(model.num_positions, false);
    for (int d : model.rotor.fixed_dofs) fixed[d] = true;
    for (int k = 0; k < model.num_positions; ++k)
      if (!fixed[k]) x0(i++) = base.q(k);
    for (int r = 0; r < model.num_rings; ++r)
      x0(i + r) = initial ? base.ring_speed(r) : options.ring_speed_guess * shaft_speed;
  }
  const double f_ref = model.static_load.size() > 0 ? model.static_load.cwiseAbs().maxCoeff() : 0.0;

  EquilibriumResult result;
  Eigen::VectorXd x = x0;
  NewtonOutcome out = newton(p, base, 1.0, f_ref, options, x, result);
  if (!out.converged) {
    // Continuation in the static load from the starting point; where it stalls, Newton
    // resumes at the full load from the last level reached, and the message reports that
    // iterate (the one returned), at the load asked for.
    const std::string direct = out.message;
    const LoadContinuation ramp = continue_in_load(
        [&](double scale, const Eigen::VectorXd& start) {
          LoadLevel level{false, start, ""};
          const NewtonOutcome o = newton(p, base, scale, f_ref, options, level.x, result);
          level.converged = o.converged;
          level.reason = o.message;
          return level;
        },
        x0, options.continuation);
    if (ramp.reached == 1.0) {
      out = {true, ""};
      x = ramp.x;
    } else {
      std::string resumed;
      if (ramp.reached > 0.0) {  // else x stays the direct attempt's last iterate
        x = ramp.x;
        out = newton(p, base, 1.0, f_ref, options, x, result);
        resumed = fmt::format("; Newton from there at the full load: {}", out.message);
      }
      if (!out.converged)
        result.message = fmt::format(
            "equilibrium at {:g} Hz under the full static load: not found; from the start: {}; "
            "the load continuation reached {:.4g} of the load ({}){}{}",
            p.speed_hz(), direct, ramp.reached, ramp.failure, resumed,
            p.most_eccentric_film(p.state(x, base)));
    }
  }
  result.converged = out.converged;
  result.state = p.state(x, base);
  return result;
}

}  // namespace

EquilibriumResult solve_equilibrium(const Model& model, double shaft_speed,
                                    ModelWorkspace& workspace, const EquilibriumOptions& options,
                                    const ModelState* initial) {
  try {
    return solve(model, shaft_speed, workspace, options, initial);
  } catch (const ReynoldsConvergenceError& e) {  // at the start or in a Jacobian: name the speed
    throw ReynoldsConvergenceError(fmt::format("equilibrium at {:g} Hz: {}",
                                               shaft_speed / (2.0 * std::numbers::pi), e.what()));
  } catch (const FilmClosedError& e) {  // a difference step of a Jacobian near the wall
    throw FilmClosedError(fmt::format("equilibrium at {:g} Hz: {}",
                                      shaft_speed / (2.0 * std::numbers::pi), e.what()),
                          e.eccentricity_ratio());
  }
}

}  // namespace whirl
