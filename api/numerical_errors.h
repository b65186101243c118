// The core's numerical exceptions (closed film, no equilibrium, Reynolds divergence, no
// steady state) as the public NumericalError.
#pragma once

#include <whirl/errors.h>

#include <string>

#include "film/film_model.h"
#include "film/reynolds_film.h"
#include "stability/operating_point.h"
#include "transient/steady_state_linearizer.h"

namespace whirl {

// Runs f; those exceptions become NumericalError naming `where`.
template <typename F>
auto numerical_errors_named(const std::string& where, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const FilmClosedError& e) {
    throw NumericalError(e.what(), where);
  } catch (const EquilibriumError& e) {
    throw NumericalError(e.what(), where);
  } catch (const ReynoldsConvergenceError& e) {
    throw NumericalError(e.what(), where);
  } catch (const SteadyStateError& e) {
    throw NumericalError(e.what(), where);
  }
}

}  // namespace whirl
