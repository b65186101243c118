// Operating point per speed (equilibrium, or the transient steady state from the run-up
// integrator) and the finite-difference linearization about it.
#include "transient/steady_state_linearizer.h"

#include <fmt/format.h>

#include <memory>

namespace whirl {
namespace {

// The paper's transient steady state (Sec. 3.1), linearized about its final state (not a
// mean over the last revolutions: below the onset the state has settled onto the
// equilibrium plus the small unbalance orbit, whose mean is the equilibrium; above it, the
// final state lies on the whirl orbit, which is what the paper linearizes about). The
// equilibrium it starts from is warm-started from the previous speed's.
LinearSystem linearize_at_transient_steady_state(const Model& model, double speed_hz,
                                                 EquilibriumLinearizer& equilibria,
                                                 const SteadyStateLinearizerOptions& options) {
  const SteadyStateResult settled =
      transient_steady_state(model, speed_hz, equilibria.equilibrium(speed_hz), options.settle_time);
  if (settled.status != RunupStatus::kCompleted)
    throw SteadyStateError(fmt::format("transient steady state at {:.6g} Hz: {}", speed_hz, settled.message));
  return linearize(model, settled.state, equilibria.workspace(), options.operating_point.linearize);
}

}  // namespace

SteadyStateLinearizerOptions linearizer_options(const CampbellSpec& campbell) {
  SteadyStateLinearizerOptions options;
  options.about = campbell.linearize_about;
  options.settle_time = campbell.settle_time;
  options.operating_point.linearize.penalty_stiffness = campbell.penalty_stiffness;
  return options;
}

SteadyStateResult transient_steady_state(const Model& model, double speed_hz,
                                         const ModelState& start, double settle_time) {
  RunupOptions runup;
  runup.initial_state = start;
  runup.quiet = true;
  RunupResult settled = settle_at_speed(model, speed_hz, settle_time, runup);
  return {settled.status, std::move(settled.message), std::move(settled.final_state)};
}

LinearizerFactory make_linearizer(const Model& model, const SteadyStateLinearizerOptions& options) {
  return [&model, options]() -> Linearizer {
    // Shared: std::function must be copyable, the linearizer (with its workspace) is not.
    auto equilibria = std::make_shared<EquilibriumLinearizer>(model, options.operating_point);
    if (options.about == OperatingPoint::kTransient)
      return [&model, options, equilibria](double speed_hz) {
        return linearize_at_transient_steady_state(model, speed_hz, *equilibria, options);
      };
    return [equilibria](double speed_hz) { return (*equilibria)(speed_hz); };
  };
}

}  // namespace whirl
