// Equilibrium, then linearization there, from rest or warm-started (operating_point.h).
#include "stability/operating_point.h"

#include <fmt/format.h>

#include <numbers>
#include <stdexcept>

#include "film/film_model.h"
#include "film/reynolds_film.h"

namespace whirl {

ModelState equilibrium_state(const Model& model, double speed_hz, ModelWorkspace& workspace,
                             const EquilibriumOptions& options) {
  const EquilibriumResult eq =
      solve_equilibrium(model, 2.0 * std::numbers::pi * speed_hz, workspace, options);
  if (!eq.converged) throw EquilibriumError(eq.message, speed_hz);
  return eq.state;
}

LinearSystem linearize_at_equilibrium(const Model& model, double speed_hz,
                                      const OperatingPointOptions& options) {
  return EquilibriumLinearizer(model, options)(speed_hz);
}

EquilibriumLinearizer::EquilibriumLinearizer(const Model& model, const OperatingPointOptions& options)
    : model_(model), options_(options), workspace_(model.make_workspace()) {}

ModelState EquilibriumLinearizer::equilibrium(double speed_hz) {
  const double omega = 2.0 * std::numbers::pi * speed_hz;
  if (last_ && last_->shaft_speed != 0.0) {
    ModelState guess = *last_;
    guess.ring_speed *= omega / last_->shaft_speed;
    try {
      const EquilibriumResult eq = solve_equilibrium(model_, omega, workspace_, options_.equilibrium, &guess);
      if (eq.converged) {
        ++starts_.warm;
        return *(last_ = eq.state);
      }
    } catch (const std::runtime_error&) {
      // A film failure on the way from the warm start: the start from rest below decides.
    }
    ++starts_.fallbacks;
  }
  ++starts_.from_rest;
  last_ = equilibrium_state(model_, speed_hz, workspace_, options_.equilibrium);
  return *last_;
}

LinearSystem EquilibriumLinearizer::operator()(double speed_hz) {
  const ModelState state = equilibrium(speed_hz);
  try {
    return linearize(model_, state, workspace_, options_.linearize);
  } catch (const FilmClosedError& e) {  // a difference step at an equilibrium near the wall
    throw FilmClosedError(fmt::format("linearization at {:g} Hz: {}", speed_hz, e.what()),
                          e.eccentricity_ratio());
  } catch (const ReynoldsConvergenceError& e) {
    throw ReynoldsConvergenceError(fmt::format("linearization at {:g} Hz: {}", speed_hz, e.what()));
  }
}

}  // namespace whirl
