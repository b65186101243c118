// FilmSpec builders for the tests that make a film by hand instead of reading a case.
#pragma once

#include "io/case_spec.h"

namespace whirl::test {

// A circular film of radius R, length L, radial clearance c (m) and viscosity eta (Pa s) in
// `model`; everything else at FilmSpec's defaults (Guembel cavitation, 48 x 12 grid, 0 Pa).
inline FilmSpec plain_film(double radius, double length, double clearance, double viscosity,
                           FilmModelKind model = FilmModelKind::kShort) {
  FilmSpec f;
  f.radius = radius;
  f.length = length;
  f.clearance = clearance;
  f.viscosity = viscosity;
  f.model = model;
  return f;
}

// The bearing film of the paper's Laval rotor (App. A.1): R = 9 mm, L = 10 mm,
// c = 3.58e-3 R, eta = 6.4 mPa s.
inline FilmSpec laval_film(FilmModelKind model = FilmModelKind::kShort) {
  return plain_film(9e-3, 10e-3, 9e-3 * 3.58e-3, 6.4e-3, model);
}

}  // namespace whirl::test
