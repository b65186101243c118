// solve_equilibrium(): damped Newton with an adaptive load-continuation fallback
// (equilibrium.h).
#include "stability/equilibrium.h"

#include <fmt/format.h>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "film/film_model.h"

namespace whirl {
namespace {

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
    for (const BearingPlacement& p : model.bearings)
      for (double c : p.bearing->clearances()) length_ = std::min(length_, c);
  }
  // Displacement scale: the smallest film clearance (a micrometre without films).
  double length_scale() const { return length_ < kNoFilm ? length_ : 1e-6; }
  int num_free() const { return static_cast<int>(free_.size()); }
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
      BearingInput in;
      for (size_t i = 0; i < p.dofs.size(); ++i) in.position(i) = s.q(p.dofs[i]);
      if (p.ring >= 0) {
        in.ring_speed = s.ring_speed(p.ring);
        in.ring_angle = s.ring_angle(p.ring);
      }
      in.shaft_speed = omega_;
      in.shaft_angle = s.shaft_angle;
      const BearingCoefficients co = p.bearing->coefficients(in, *ws_.bearings[b]);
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
  const Model& model_;
  double omega_;
  ModelWorkspace& ws_;
  std::vector<int> index_;  // position -> free index or -1
  std::vector<int> free_;
  static constexpr double kNoFilm = 1e300;
  double length_ = kNoFilm;
};

struct NewtonOutcome {
  bool converged = false;
  std::string message;
};

// Newton at one load scale from x (updated in place).
// Forces are measured against the larger of the applied load (f_static = |F_g|_inf of the
// full load) and the force of the stiffest free DOF displaced by one clearance, which also
// scales an unloaded problem.
NewtonOutcome newton(const StaticProblem& p, const ModelState& base, double scale,
                     double f_static, const EquilibriumOptions& o, Eigen::VectorXd& x,
                     EquilibriumResult& result) {
  const int nf = p.num_free();
  double f_ref = std::max(1e-300, scale * f_static);
  const double w_ref = std::max(std::abs(p.omega()), 1.0);  // ring-speed scale, rad/s
  std::optional<Eigen::VectorXd> torque_ref;
  auto norm = [&](const Eigen::VectorXd& r) {
    double n2 = r.head(nf).squaredNorm() / (f_ref * f_ref);
    if (torque_ref) n2 += r.tail(r.size() - nf).cwiseQuotient(*torque_ref).squaredNorm();
    return std::sqrt(n2);
  };
  Eigen::VectorXd r;
  try {
    r = p.residual(p.state(x, base), scale);
  } catch (const FilmClosedError& e) {
    return {false, fmt::format("the starting point closes a film ({})", e.what())};
  }
  for (int it = 0; it < o.max_iterations; ++it) {
    ++result.iterations;
    const ModelState s = p.state(x, base);
    const Eigen::SparseMatrix<double> j = p.jacobian(s);
    if (it == 0 && nf > 0)
      f_ref = std::max(f_ref, j.diagonal().head(nf).cwiseAbs().maxCoeff() * p.length_scale());
    if (!torque_ref && r.size() > nf) {
      // Torque scale |dT/dw| Omega: the torque a ring-speed error of order Omega produces.
      torque_ref = Eigen::VectorXd(r.size() - nf);
      for (int k = 0; k < r.size() - nf; ++k)
        (*torque_ref)(k) = std::max(std::abs(j.coeff(nf + k, nf + k)) * w_ref, 1e-300);
    }
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(j);
    if (lu.info() != Eigen::Success)
      return {false, "singular Jacobian (a free DOF without stiffness from structure or films)"};
    const Eigen::VectorXd dx = lu.solve(-r);
    const double force_res = nf > 0 ? r.head(nf).cwiseAbs().maxCoeff() / f_ref : 0.0;
    const double ring_step = r.size() > nf ? dx.tail(r.size() - nf).cwiseAbs().maxCoeff() / w_ref : 0.0;
    if (force_res <= o.tolerance && ring_step <= o.tolerance) {
      result.residual = force_res * f_ref;
      return {true, ""};
    }
    const double n0 = norm(r);
    double alpha = 1.0;
    bool accepted = false;
    std::string last_error;
    for (int h = 0; h <= o.max_halvings; ++h, alpha *= 0.5) {
      const Eigen::VectorXd trial = x + alpha * dx;
      try {
        const Eigen::VectorXd rt = p.residual(p.state(trial, base), scale);
        if (norm(rt) < (1.0 - 1e-4 * alpha) * n0) {
          x = trial;
          r = rt;
          accepted = true;
          break;
        }
      } catch (const FilmClosedError& e) {
        last_error = e.what();
      }
    }
    // The films' own solves are converged to ~1e-8 relative: a state that no damped step can
    // improve any more is at that noise level, not a failure, once it is this close.
    if (!accepted && force_res <= o.stagnation_tolerance && ring_step <= o.stagnation_tolerance) {
      result.residual = force_res * f_ref;
      return {true, ""};
    }
    if (!accepted)
      return {false, fmt::format("no damped Newton step reduced the residual at iteration {} "
                                 "(relative force residual {:g}{}{})",
                                 it + 1, force_res, last_error.empty() ? "" : "; ", last_error)};
  }
  double force_res = 0.0;
  if (nf > 0) force_res = r.head(nf).cwiseAbs().maxCoeff() / f_ref;
  return {false, fmt::format("Newton did not converge in {} iterations (relative force "
                             "residual {:g})", o.max_iterations, force_res)};
}

// Continuation in the static load from x (updated to the last level that converged): levels
// 1/n, 2/n, ... (n = load_steps); a level that fails is retried at half the distance from the
// last converged one, at most kMaxCuts times. Returns the load scale reached (1: converged).
double load_continuation(const StaticProblem& p, const ModelState& base, double f_static,
                         const EquilibriumOptions& o, Eigen::VectorXd& x,
                         EquilibriumResult& result, std::string& failure) {
  constexpr int kMaxCuts = 3;
  double reached = 0.0, step = 1.0 / o.load_steps;
  for (int cuts = 0; reached < 1.0;) {
    const double scale = reached + step > 1.0 - 1e-12 ? 1.0 : reached + step;  // 10 x 0.1 = 1
    Eigen::VectorXd trial = x;
    const NewtonOutcome out = newton(p, base, scale, f_static, o, trial, result);
    if (out.converged) {
      x = trial;
      reached = scale;
      continue;
    }
    failure = fmt::format("at {:.4g} of the load: {}", scale, out.message);
    if (++cuts > kMaxCuts) break;
    step *= 0.5;
  }
  return reached;
}

}  // namespace

EquilibriumResult solve_equilibrium(const Model& model, double shaft_speed,
                                    ModelWorkspace& workspace, const EquilibriumOptions& options,
                                    const ModelState* initial) {
  if (!(options.tolerance > 0.0) || options.max_iterations < 1 || options.max_halvings < 0 ||
      options.load_steps < 1)
    throw std::invalid_argument(
        "solve_equilibrium: options out of range; expected tolerance > 0, max_iterations >= 1, "
        "max_halvings >= 0, load_steps >= 1");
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
    Eigen::VectorXd xc = x0;
    std::string stalled;
    const double reached = load_continuation(p, base, f_ref, options, xc, result, stalled);
    if (reached == 1.0) {
      out = {true, ""};
      x = xc;
    } else {
      std::string resumed;
      if (reached > 0.0) {
        x = xc;
        out = newton(p, base, 1.0, f_ref, options, x, result);
        resumed = fmt::format("; Newton from there at the full load: {}", out.message);
      }
      if (!out.converged)
        result.message = fmt::format(
            "equilibrium at {:g} Hz under the full static load: not found; from the start: {}; "
            "the load continuation reached {:.4g} of the load (failed {}){}",
            p.speed_hz(), direct, reached, stalled, resumed);
    }
  }
  result.converged = out.converged;
  result.state = p.state(x, base);
  return result;
}

}  // namespace whirl
