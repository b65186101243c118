// How well a film resolves its own force: the part its pressure solve's stopping rule
// leaves open, for the equilibrium solvers' acceptance tests (docs/numerics.md,
// "Equilibrium acceptance").
#pragma once

#include "film/film_model.h"

namespace whirl {

// Force (N) of the film's solve tolerance applied at every node: tol max|p - p_ambient|
// over the whole film area 2 pi R L; 0 for the closed-form films.
double film_tolerance_force(const FilmModel& film, double max_pressure);

}  // namespace whirl
