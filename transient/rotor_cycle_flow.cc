// The constant-speed run-up DAE as a flow over its differential state; see rotor_cycle_flow.h.
#include "transient/rotor_cycle_flow.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "transient/ida_session.h"
#include "transient/runup_problem.h"
#include "units/rotation.h"

namespace whirl {
namespace {

// Position scale without any film (linear bearings only), m.
constexpr double kScaleWithoutFilm = 1e-5;
// IDA runs dense LU up to this many unknowns, KLU above (RunupOptions::dense_limit).
constexpr int kDenseLimit = 100;
// A start farther than this (in units of scale()) from the last integration's end is a jump.
constexpr double kNearLastEnd = 0.05;

double smallest_clearance(const Model& model) {
  double c = std::numeric_limits<double>::infinity();
  for (const BearingPlacement& b : model.bearings)
    for (double ci : b.bearing->clearances()) c = std::min(c, ci);
  return std::isfinite(c) ? c : kScaleWithoutFilm;
}

}  // namespace

RotorCycleFlow::RotorCycleFlow(const Model& model, double speed_hz, const RotorFlowOptions& options)
    : model_(model), options_(options), speed_hz_(speed_hz), clearance_(smallest_clearance(model)),
      last_(model.rest_state()) {
  if (!model.rotor.unbalance.empty())
    throw std::invalid_argument("periodic orbits: the model must have no unbalance (the system is then autonomous)");
  rebuild();
  const ReducedDae& dae = problem_->dae();
  const Eigen::VectorXd id = dae.differential_id();
  for (int i = 0; i < dae.size(); ++i) {
    const bool ring_angle = dae.num_rings() > 0 && i >= dae.ring_angle_index(0);
    if (id(i) != 0.0 && !ring_angle) y_index_.push_back(i);
  }
}

RotorCycleFlow::~RotorCycleFlow() = default;

void RotorCycleFlow::set_parameter(double speed_hz) {
  if (speed_hz == speed_hz_ && problem_) return;
  speed_hz_ = speed_hz;
  rebuild();
}

void RotorCycleFlow::rebuild(bool coarse) {
  coarse_ = coarse;
  if (!(speed_hz_ > 0.0)) throw std::invalid_argument(fmt::format("periodic orbits: speed {} Hz; expected > 0", speed_hz_));
  profile_ = std::make_unique<SpeedProfile>(SpeedProfile::constant(speed_hz_));
  const double omega = speed_hz_ / kHzPerRad;
  problem_ = std::make_unique<RunupProblem>(model_, *profile_, 0.0, coarse ? options_.settle_atol : options_.atol,
                                            coarse ? options_.settle_rtol : options_.rtol, omega);
}

Eigen::VectorXd RotorCycleFlow::scale() const {
  const ReducedDae& dae = problem_->dae();
  const double omega = speed_hz_ / kHzPerRad;
  Eigen::VectorXd s(dimension());
  for (int i = 0; i < dimension(); ++i) {
    const int y = y_index_[i];
    s(i) = y < dae.num_free() ? clearance_ : y < 2 * dae.num_free() ? clearance_ * omega : omega;
  }
  return s;
}

Eigen::VectorXd RotorCycleFlow::reduce(const ModelState& s) const {
  Eigen::VectorXd y(problem_->size()), yp(problem_->size());
  problem_->pack(s, y.data(), yp.data());
  Eigen::VectorXd x(dimension());
  for (int i = 0; i < dimension(); ++i) x(i) = y(y_index_[i]);
  return x;
}

ModelState RotorCycleFlow::expand(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y(problem_->size()), yp(problem_->size());
  problem_->pack(last_, y.data(), yp.data());
  for (int i = 0; i < dimension(); ++i) y(y_index_[i]) = x(i);
  return problem_->state_at(0.0, y.data());
}

int RotorCycleFlow::position_component(int dof) const {
  const int k = problem_->dae().free_index(dof);
  const auto it = std::find(y_index_.begin(), y_index_.end(), k < 0 ? -1 : problem_->dae().position_index(k));
  return it == y_index_.end() ? -1 : static_cast<int>(it - y_index_.begin());
}

int RotorCycleFlow::velocity_component(int dof) const {
  const int k = problem_->dae().free_index(dof);
  const auto it = std::find(y_index_.begin(), y_index_.end(), k < 0 ? -1 : problem_->dae().velocity_index(k));
  return it == y_index_.end() ? -1 : static_cast<int>(it - y_index_.begin());
}

// Each integration starts at the time the last one ended (the system is autonomous), so
// that the massless balance's extrapolation from its last solutions (massless_balance.h)
// carries over to a start near the last end: the next shooting iterate or difference. A
// start far from it gets a fresh problem, without that history.
template <class Visit>
void RotorCycleFlow::integrate(const Eigen::VectorXd& x0, const std::vector<double>& outputs, bool coarse,
                               Visit&& visit) {
  if (coarse != coarse_ || (x0 - reduce(last_)).cwiseQuotient(scale()).lpNorm<Eigen::Infinity>() > kNearLastEnd) {
    rebuild(coarse);
    last_time_ = 0.0;
  }
  const double t0 = last_time_, end = t0 + outputs.back();
  IdaSetup setup;
  setup.start_time = t0;
  setup.rtol = coarse ? options_.settle_rtol : options_.rtol;
  setup.sample_spacing = outputs.back() / options_.min_steps;
  setup.sparse = problem_->size() > kDenseLimit;
  setup.stops = {end};
  IdaSession ida(*problem_, expand(x0), setup);
  const auto failed = [&](const char* where) {
    const CallbackEvents& e = ida.events();
    std::string why = e.film_closed ? fmt::format("film closed ({})", e.film_closed->what())
                      : ida.failure() ? IdaSession::flag_name(ida.failure()->flag) : std::string("unknown");
    for (const std::string* more : {&e.ida_message, &e.fatal, &e.recoverable})
      if (!more->empty()) why += "; " + *more;
    // The problem and its history stay: a retry (a backward difference, a shorter step)
    // starts at t0 again, from the massless balance's solutions before it.
    return FlowError(fmt::format("{} at {:.6g} Hz, t = {:.6g} s: {}", where, speed_hz_, ida.time() - t0, why));
  };
  const double first = outputs.front() > 0.0 ? outputs.front() : setup.sample_spacing;
  if (!ida.start(t0 + std::min(first, setup.sample_spacing))) throw failed("IDACalcIC");
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (t0 + outputs[k] > ida.time() && !ida.advance(t0 + outputs[k])) throw failed("IDASolve");
    visit(k, ida.y(), ida.yp());
  }
  last_ = problem_->state_at(ida.time(), ida.y());
  last_time_ = ida.time();
}

void RotorCycleFlow::advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end, Eigen::VectorXd& rate_end) {
  x_end.resize(dimension());
  rate_end.resize(dimension());
  integrate(x0, {period}, false, [&](std::size_t, const double* y, const double* yp) {
    for (int i = 0; i < dimension(); ++i) {
      x_end(i) = y[y_index_[i]];
      rate_end(i) = yp[y_index_[i]];
    }
  });
}

std::vector<ModelState> RotorCycleFlow::trajectory(const Eigen::VectorXd& x0, double duration, int count,
                                                   bool coarse) {
  std::vector<double> outputs;
  for (int k = 0; k <= count; ++k) outputs.push_back(duration * k / count);
  std::vector<ModelState> states;
  integrate(x0, outputs, coarse, [&](std::size_t k, const double* y, const double*) {
    states.push_back(problem_->state_at(last_time_ + outputs[k], y));
  });
  return states;
}

}  // namespace whirl
