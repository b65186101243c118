// Shared set-up of the film validation tests: a plain Reynolds film, a displaced journal,
// the rotation of the loads into the frame of the line of centres, and Ocvirk's short-bearing
// load in that frame.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "film/film_model.h"
#include "io/case_spec.h"
#include "support/film_spec.h"

namespace whirl::test {

// R = 10 mm, c = 10 um (c/R = 1e-3), eta = 10 mPa s: the O(c/R) terms the Reynolds
// equation drops stay at 1e-3, below every tolerance that is not about them.
inline FilmSpec reynolds_film(double length_over_diameter, int n_phi, int n_x,
                              CavitationKind cavitation) {
  FilmSpec s = plain_film(0.01, length_over_diameter * 2.0 * 0.01, 10e-6, 0.01,
                          FilmModelKind::kReynolds);
  s.cavitation = cavitation;
  s.n_phi = n_phi;
  s.n_x = n_x;
  return s;
}

// Journal displaced by eps c along the angle phi_e, spinning at omega.
inline FilmKinematics displaced(const FilmSpec& s, double eps, double phi_e, double omega) {
  FilmKinematics k;
  k.eccentricity = eps * s.clearance * Eigen::Vector2d(std::cos(phi_e), std::sin(phi_e));
  k.omega_inner = omega;
  return k;
}

// Force components along the line of centres (from the bore centre to the journal centre)
// and perpendicular to it, positive in the direction of rotation.
inline Eigen::Vector2d radial_tangential(const FilmKinematics& k, const Eigen::Vector2d& f) {
  const Eigen::Vector2d er = k.eccentricity.normalized();
  const Eigen::Vector2d et(-er.y(), er.x());
  return {f.dot(er), f.dot(et)};
}

// Ocvirk's short-bearing load on the journal along (-) and across the line of centres, pi
// film, journal speed omega, bore at rest (Hamrock, Schmid & Jacobson, "Fundamentals of Fluid
// Film Lubrication", 2nd ed., 2004, Ch. 10; Childs, "Turbomachinery Rotordynamics", 1993,
// Ch. 3): W_r = eta omega R L^3 eps^2 / (c^2 (1-eps^2)^2),
//         W_t = pi eta omega R L^3 eps / (4 c^2 (1-eps^2)^(3/2)).
inline Eigen::Vector2d ocvirk_rt(const FilmSpec& s, double eps, double omega) {
  const double f = s.viscosity * omega * s.radius * std::pow(s.length, 3) /
                   (s.clearance * s.clearance);
  return {-f * eps * eps / std::pow(1 - eps * eps, 2),
          f * std::numbers::pi * eps / (4 * std::pow(1 - eps * eps, 1.5))};
}

}  // namespace whirl::test
