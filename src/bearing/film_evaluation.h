// Evaluation of one film of a bearing, naming the bearing and the film when it closes or
// its pressure solve fails.
#pragma once

#include <string>

#include "film/film_model.h"
#include "film/reynolds_film.h"

namespace whirl {

// where: e.g. "bearing 'turbine', inner film"; prefixed to a FilmClosedError's or a
// ReynoldsConvergenceError's message.
inline FilmLoads evaluate_film(const FilmModel& film, const FilmKinematics& k, FilmWorkspace& ws,
                               const std::string& where) {
  try {
    return film.compute(k, ws);
  } catch (const FilmClosedError& e) {
    throw FilmClosedError(where + ": " + e.what(), e.eccentricity_ratio());
  } catch (const ReynoldsConvergenceError& e) {
    throw ReynoldsConvergenceError(where + ": " + e.what());
  }
}

}  // namespace whirl
