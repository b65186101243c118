// Shooting for periodic orbits and their Floquet multipliers; see periodic_orbit.h.
#include "stability/periodic_orbit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace whirl {
namespace {

// Thrown before an integration once the stop flag is set; solve() turns it into a status.
struct Interrupted {};

// The unknowns' current values and what one flow evaluation gave there.
struct Iterate {
  Eigen::VectorXd x0;
  double period = 0.0, parameter = 0.0;
  Eigen::VectorXd x_end, rate_end, residual;  // residual: (x(T) - x(0)) / scale
};

class Shooter {
 public:
  Shooter(AutonomousFlow& flow, const ShootingSpec& spec, const ShootingOptions& options)
      : flow_(flow), spec_(spec), options_(options), scale_(flow.scale()), n_(flow.dimension()) {
    if (scale_.size() != n_ || (scale_.array() <= 0.0).any())
      throw std::invalid_argument("shooting: the flow's scale must have one positive entry per component");
    const std::size_t needed = spec.free_parameter ? 2 : 1;
    if (spec.fixed.size() != needed)
      throw std::invalid_argument(fmt::format("shooting: {} fixed components given; expected {}",
                                              spec.fixed.size(), needed));
    std::vector<bool> fixed(n_, false);
    for (const auto& [i, value] : spec.fixed) {
      if (i < 0 || i >= n_ || fixed[i]) throw std::invalid_argument(fmt::format("shooting: fixed component {}", i));
      fixed[i] = true;
    }
    for (int i = 0; i < n_; ++i)
      if (!fixed[i]) free_.push_back(i);
  }

  PeriodicOrbit solve(const Eigen::VectorXd& x0, double period) {
    if (x0.size() != n_ || !(period > 0.0)) throw std::invalid_argument("shooting: start of the wrong size or period <= 0");
    PeriodicOrbit orbit;
    Iterate it;
    it.x0 = x0;
    it.period = period;
    it.parameter = flow_.parameter();
    for (const auto& [i, value] : spec_.fixed) it.x0(i) = value;
    try {
      evaluate(it);
    } catch (const FlowError& e) {
      orbit.message = fmt::format("the flow failed from the start: {}", e.what());
      return orbit;
    } catch (const Interrupted&) {
      return interrupted(orbit, it);
    }
    try {
      iterate(orbit, it);
    } catch (const Interrupted&) {
      return interrupted(orbit, it);
    }
    orbit.x0 = it.x0;
    orbit.period = it.period;
    orbit.parameter = it.parameter;
    return orbit;
  }

 private:
  PeriodicOrbit& interrupted(PeriodicOrbit& orbit, const Iterate& it) {
    if (spec_.free_parameter) flow_.set_parameter(it.parameter);
    orbit.status = ShootingStatus::kInterrupted;
    orbit.message = fmt::format("interrupted after {} Newton iterations", orbit.iterations);
    orbit.x0 = it.x0;
    orbit.period = it.period;
    orbit.parameter = it.parameter;
    return orbit;
  }

  // Newton iterations from the evaluated start until converged, out of iterations or failed.
  void iterate(PeriodicOrbit& orbit, Iterate& it) {
    for (orbit.iterations = 0;; ++orbit.iterations) {
      iteration_ = orbit.iterations;
      integration_ = 1;  // the residual at this iterate is evaluated
      try {
        orbit.monodromy = monodromy(it, options_.difference_step);
      } catch (const FlowError& e) {
        orbit.status = ShootingStatus::kFailed;
        orbit.message = fmt::format("the flow failed in the monodromy's differences: {}", e.what());
        break;
      }
      orbit.residual = it.residual.lpNorm<Eigen::Infinity>();
      if (orbit.residual < options_.tolerance) {
        const double motion = it.rate_end.cwiseQuotient(scale_).lpNorm<Eigen::Infinity>() * it.period;
        orbit.status = motion < options_.equilibrium_motion ? ShootingStatus::kEquilibrium : ShootingStatus::kConverged;
        if (orbit.status == ShootingStatus::kEquilibrium)
          orbit.message = fmt::format("converged onto an equilibrium (motion {:.3g} of scale per period)", motion);
        else
          refine_monodromy(orbit, it);
        break;
      }
      if (orbit.iterations >= options_.max_iterations) {
        orbit.status = ShootingStatus::kNotConverged;
        orbit.message = fmt::format("no convergence in {} Newton iterations (residual {:.3g} of scale)",
                                    options_.max_iterations, orbit.residual);
        break;
      }
      Eigen::VectorXd step;
      try {
        step = newton_step(it, orbit.monodromy);
      } catch (const FlowError& e) {  // in the parameter's difference
        orbit.message = fmt::format("the flow failed in the parameter's difference: {}", e.what());
      }
      if (!orbit.message.empty() || !step.allFinite() || !take_step(it, step, orbit.message)) {
        if (orbit.message.empty()) orbit.message = "singular shooting Jacobian";
        orbit.status = ShootingStatus::kFailed;
        break;
      }
    }
  }

  // The flow from x0 over period, unless the stop flag is set.
  void advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end, Eigen::VectorXd& rate_end) {
    if (options_.stop && options_.stop->load()) throw Interrupted{};
    if (options_.progress) options_.progress(iteration_, integration_++, n_ + 1);
    flow_.advance(x0, period, x_end, rate_end);
  }

  void evaluate(Iterate& it) {
    if (spec_.free_parameter) flow_.set_parameter(it.parameter);
    advance(it.x0, it.period, it.x_end, it.rate_end);
    it.residual = (it.x_end - it.x0).cwiseQuotient(scale_);
  }

  // Differences of x(T) in each component of x(0) with steps `step` of scale, forward
  // (direction +1) or backward (-1); the other one where the step leaves the flow's domain
  // (e.g. closes a film near eps = 1).
  Eigen::MatrixXd monodromy(const Iterate& it, double step, double direction = 1.0) {
    Eigen::MatrixXd m(n_, n_);
    Eigen::VectorXd x = it.x0, x_end, rate;
    for (int j = 0; j < n_; ++j) {
      const double h = direction * step * scale_(j);
      try {
        x(j) = it.x0(j) + h;
        advance(x, it.period, x_end, rate);
        m.col(j) = (x_end - it.x_end) / h;
      } catch (const FlowError&) {
        x(j) = it.x0(j) - h;
        advance(x, it.period, x_end, rate);
        m.col(j) = (it.x_end - x_end) / h;
      }
      x(j) = it.x0(j);
    }
    return m;
  }

  // |M f - f| / |f| in scaled units, f the flow's direction at the orbit: 0 for an exact
  // monodromy (f is the trivial multiplier's eigenvector).
  double flow_direction_error(const Eigen::MatrixXd& m, const Iterate& it) const {
    const Eigen::VectorXd f = it.rate_end.cwiseQuotient(scale_);
    const Eigen::VectorXd mf = (m * it.rate_end).cwiseQuotient(scale_);
    return (mf - f).norm() / f.norm();
  }

  // The converged orbit's monodromy, for its multipliers: where the Newton iteration's forward
  // differences fail the flow-direction check, central differences at floquet_step, kept when
  // they pass it better (a failed integration keeps the forward ones).
  void refine_monodromy(PeriodicOrbit& orbit, const Iterate& it) {
    orbit.flow_direction_error = flow_direction_error(orbit.monodromy, it);
    if (!(options_.floquet_step > 0.0) || orbit.flow_direction_error <= options_.floquet_check) return;
    ++iteration_;
    integration_ = 1;
    try {
      const Eigen::MatrixXd central =
          0.5 * (monodromy(it, options_.floquet_step, 1.0) + monodromy(it, options_.floquet_step, -1.0));
      const double error = flow_direction_error(central, it);
      if (error < orbit.flow_direction_error) orbit.monodromy = central, orbit.flow_direction_error = error;
    } catch (const FlowError&) {
    }
  }

  // The Newton step in scaled unknowns: free components / scale, dT / T, dp / |p|.
  Eigen::VectorXd newton_step(Iterate& it, const Eigen::MatrixXd& m) {
    Eigen::MatrixXd jac(n_, n_);
    int c = 0;
    for (int j : free_) {
      Eigen::VectorXd column = m.col(j) * scale_(j);
      column(j) -= scale_(j);
      jac.col(c++) = column.cwiseQuotient(scale_);
    }
    jac.col(c++) = it.rate_end.cwiseQuotient(scale_) * it.period;
    if (spec_.free_parameter) jac.col(c) = parameter_derivative(it).cwiseQuotient(scale_) * parameter_unit(it);

    return jac.partialPivLu().solve(-it.residual);
  }

  double parameter_unit(const Iterate& it) const { return std::max(std::abs(it.parameter), 1e-12); }

  Eigen::VectorXd parameter_derivative(Iterate& it) {
    const double h = options_.difference_step * parameter_unit(it);
    Eigen::VectorXd x_end, rate;
    flow_.set_parameter(it.parameter + h);
    try {
      advance(it.x0, it.period, x_end, rate);
    } catch (...) {
      flow_.set_parameter(it.parameter);
      throw;
    }
    flow_.set_parameter(it.parameter);
    return (x_end - it.x_end) / h;
  }

  // Applies the step (shortened to max_step, halved while the flow fails); false on failure.
  bool take_step(Iterate& it, Eigen::VectorXd step, std::string& message) {
    const double longest = step.lpNorm<Eigen::Infinity>();
    if (longest > options_.max_step) step *= options_.max_step / longest;
    std::string last_failure;
    for (int attempt = 0; attempt <= options_.step_halvings; ++attempt, step *= 0.5) {
      Iterate trial = it;
      int c = 0;
      for (int j : free_) trial.x0(j) += step(c++) * scale_(j);
      trial.period *= std::exp(step(c++));
      if (spec_.free_parameter) trial.parameter += step(c) * parameter_unit(it);
      try {
        evaluate(trial);
        it = std::move(trial);
        return true;
      } catch (const FlowError& e) {
        last_failure = e.what();
      }
    }
    if (spec_.free_parameter) flow_.set_parameter(it.parameter);
    message = fmt::format("the flow failed along the Newton step, also after {} halvings: {}", options_.step_halvings,
                          last_failure);
    return false;
  }

  AutonomousFlow& flow_;
  const ShootingSpec& spec_;
  const ShootingOptions& options_;
  Eigen::VectorXd scale_;
  int n_;
  std::vector<int> free_;
  int iteration_ = 0, integration_ = 0;  // for progress
};

}  // namespace

const char* to_string(ShootingStatus s) {
  switch (s) {
    case ShootingStatus::kConverged: return "converged";
    case ShootingStatus::kNotConverged: return "not_converged";
    case ShootingStatus::kFailed: return "failed";
    case ShootingStatus::kEquilibrium: return "equilibrium";
    case ShootingStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

PeriodicOrbit shoot_periodic_orbit(AutonomousFlow& flow, const Eigen::VectorXd& x0, double period,
                                   const ShootingSpec& spec, const ShootingOptions& options) {
  return Shooter(flow, spec, options).solve(x0, period);
}

FloquetMultipliers floquet_multipliers(const Eigen::MatrixXd& monodromy, double period) {
  FloquetMultipliers f;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(monodromy, false);
  const Eigen::VectorXcd mu = solver.eigenvalues();
  f.all.assign(mu.data(), mu.data() + mu.size());
  if (f.all.empty()) return f;
  const auto nearest = std::min_element(f.all.begin(), f.all.end(), [](auto a, auto b) {
    return std::abs(a - 1.0) < std::abs(b - 1.0);
  });
  f.trivial = *nearest;
  f.trivial_distance = std::abs(f.trivial - 1.0);
  for (auto it = f.all.begin(); it != f.all.end(); ++it)
    if (it != nearest) f.nontrivial.push_back(*it);
  std::sort(f.nontrivial.begin(), f.nontrivial.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  f.stable = true;
  for (const auto& m : f.nontrivial) {
    f.exponents.push_back(std::log(std::abs(m)) / period);
    f.stable = f.stable && std::abs(m) < 1.0;
  }
  return f;
}

}  // namespace whirl
