// film_tolerance_force() (film_accuracy.h).
#include "film/film_accuracy.h"

#include <cmath>
#include <numbers>

namespace whirl {

double film_tolerance_force(const FilmModel& film, double max_pressure) {
  const FilmSpec& s = film.spec();
  const double area = 2.0 * std::numbers::pi * s.radius * s.length;
  return film.solve_tolerance() * std::abs(max_pressure - s.ambient_pressure) * area;
}

}  // namespace whirl
