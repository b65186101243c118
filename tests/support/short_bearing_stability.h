// Shared closed forms and set-up of the short-bearing tests (film_short_bearing_test.cc,
// stability_lund_short_bearing_test.cc, stability_jeffcott_short_bearing_test.cc): the Ocvirk
// short bearing with a pi-film, its static load relation and dimensionless stiffness and
// damping coefficients, the two quantities of Lund's threshold (effective stiffness and whirl
// ratio) evaluated from them and the rigid-rotor threshold speed; the film, load and Campbell
// sweep the two stability tests share.
//
// Closed forms (Friswell, Penny, Garvey, Lees, Dynamics of Rotating Machines, 2010, Sec. 5.5,
// short bearing): with the Sommerfeld-type load relation
//   f = eta Omega R L^3 / (4 c^2) * eps sqrt(pi^2 (1 - eps^2) + 16 eps^2) / (1 - eps^2)^2,
// K = (f/c) a, C = (f/(c Omega)) b in axes u perpendicular to the load and v along it (the
// load acting in -v; whirl's y and z for a load in -z),
//   h0 = 1 / (pi^2 (1 - eps^2) + 16 eps^2)^1.5,
//   a_uu = 4 h0 (pi^2 (2 - eps^2) + 16 eps^2),
//   a_uv = h0 pi (pi^2 (1 - eps^2)^2 - 16 eps^4) / (eps sqrt(1 - eps^2)),
//   a_vu = -h0 pi (pi^2 (1 - eps^2)(1 + 2 eps^2) + 32 eps^2 (1 + eps^2)) / (eps sqrt(1 - eps^2)),
//   a_vv = 4 h0 (pi^2 (1 + 2 eps^2) + 32 eps^2 (1 + eps^2) / (1 - eps^2)),
//   b_uu = 2 pi h0 sqrt(1 - eps^2) (pi^2 (1 + 2 eps^2) - 16 eps^2) / eps,
//   b_uv = b_vu = -8 h0 (pi^2 (1 + 2 eps^2) - 16 eps^2),
//   b_vv = 2 pi h0 (pi^2 (1 - eps^2)^2 + 48 eps^2) / (eps sqrt(1 - eps^2)).
// Lund's threshold (Lund 1966; Friswell Sec. 5.6): a journal whose film is loaded by a
// "dynamic stiffness" k_eq (for a rigid rotor of mass m: k_eq = m nu^2) whirls neutrally,
// lambda = i nu with nu = gamma Omega, where det(a - kbar I + i gamma b) = 0, kbar = k_eq c / f.
// Its imaginary part gives the film's effective stiffness
//   kappa = (a_uu b_vv + a_vv b_uu - a_uv b_vu - a_vu b_uv) / (b_uu + b_vv) = kbar,
// its real part the whirl ratio  gamma^2 = ((a_uu - kappa)(a_vv - kappa) - a_uv a_vu) /
// (b_uu b_vv - b_uv b_vu); both depend on eps alone. gamma^2 < 0 (eps > ~0.756): no neutral
// whirl, stable at any k_eq.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/case_spec.h"
#include "stability/campbell.h"
#include "stability/operating_point.h"
#include "support/film_spec.h"

namespace whirl::test {

inline constexpr double kShortPi = std::numbers::pi;

// The film of the tests: R = 20 mm, L = 10 mm (L/D = 0.25, where short-bearing theory is the
// model itself, not an approximation of it), c = 50 um, eta = 10 mPa s.
struct ShortBearingGeometry {
  double radius = 0.02, length = 0.01, clearance = 50e-6, viscosity = 0.01;
};

inline FilmSpec short_film(const ShortBearingGeometry& g) {
  return plain_film(g.radius, g.length, g.clearance, g.viscosity);
}

// The journal bearing "bearing" with that film at rotor node `node`.
inline BearingSpec short_bearing(const ShortBearingGeometry& g, int node) {
  BearingSpec b;
  b.name = "bearing";
  b.node = node;
  b.kind = BearingKind::kJournal;
  b.film = short_film(g);
  return b;
}

// The static load of the stability tests: a 10 kg journal (rigid rotor) or disk (Jeffcott
// rotor) under gravity.
inline constexpr double kRotorMass = 10.0, kGravity = 9.81;

// Dimensionless coefficients a, b (rows/columns u, v) at eccentricity ratio e.
struct ShortBearingCoefficients {
  Eigen::Matrix2d a, b;
};

inline ShortBearingCoefficients short_bearing_coefficients(double e) {
  const double pi = kShortPi, pi2 = pi * pi, e2 = e * e, s = std::sqrt(1 - e2);
  const double h0 = 1.0 / std::pow(pi2 * (1 - e2) + 16 * e2, 1.5);
  ShortBearingCoefficients c;
  c.a(0, 0) = 4 * h0 * (pi2 * (2 - e2) + 16 * e2);
  c.a(0, 1) = h0 * pi * (pi2 * (1 - e2) * (1 - e2) - 16 * e2 * e2) / (e * s);
  c.a(1, 0) = -h0 * pi * (pi2 * (1 - e2) * (1 + 2 * e2) + 32 * e2 * (1 + e2)) / (e * s);
  c.a(1, 1) = 4 * h0 * (pi2 * (1 + 2 * e2) + 32 * e2 * (1 + e2) / (1 - e2));
  c.b(0, 0) = 2 * pi * h0 * s * (pi2 * (1 + 2 * e2) - 16 * e2) / e;
  c.b(0, 1) = c.b(1, 0) = -8 * h0 * (pi2 * (1 + 2 * e2) - 16 * e2);
  c.b(1, 1) = 2 * pi * h0 * (pi2 * (1 - e2) * (1 - e2) + 48 * e2) / (e * s);
  return c;
}

// kappa = K_eff c / f and gamma^2 = (nu / Omega)^2 of the neutral whirl.
struct LundThreshold {
  double kappa, gamma2;
};

inline LundThreshold lund_threshold(double e) {
  const ShortBearingCoefficients c = short_bearing_coefficients(e);
  const Eigen::Matrix2d& a = c.a;
  const Eigen::Matrix2d& b = c.b;
  const double kappa = (a(0, 0) * b(1, 1) + a(1, 1) * b(0, 0) - a(0, 1) * b(1, 0) - a(1, 0) * b(0, 1)) /
                       (b(0, 0) + b(1, 1));
  const double gamma2 = ((a(0, 0) - kappa) * (a(1, 1) - kappa) - a(0, 1) * a(1, 0)) /
                        (b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0));
  return {kappa, gamma2};
}

// Root of f on [lo, hi] by bisection (f changes sign there).
template <class F>
double bisect(F f, double lo, double hi) {
  const bool lo_negative = f(lo) < 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) < 0) == lo_negative ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The load relation above: the static load (N) at Omega (rad/s) and eccentricity ratio e.
inline double short_bearing_load(const ShortBearingGeometry& g, double omega, double e) {
  const double scale = g.viscosity * omega * g.radius * std::pow(g.length, 3) / (4 * g.clearance * g.clearance);
  return scale * e * std::sqrt(kShortPi * kShortPi * (1 - e * e) + 16 * e * e) / std::pow(1 - e * e, 2);
}

// Static eccentricity ratio at Omega (rad/s) under the load f (N): the load relation inverted.
inline double static_eccentricity(const ShortBearingGeometry& g, double omega, double load) {
  return bisect([&](double e) { return short_bearing_load(g, omega, e) - load; }, 1e-9, 1 - 1e-9);
}

// Lund's threshold of a rigid rotor of mass m per bearing under the load f (N): the Omega
// (rad/s) in [lo, hi] where m c Omega^2 / f = kappa / gamma^2 at eps(Omega) (the film's dynamic
// load is the journal's inertia, k_eq = m gamma^2 Omega^2).
inline double rigid_rotor_threshold(const ShortBearingGeometry& g, double mass, double load,
                                    double lo, double hi) {
  return bisect([&](double w) {
    const LundThreshold l = lund_threshold(static_eccentricity(g, w, load));
    return mass * g.clearance * w * w / load - l.kappa / l.gamma2;
  }, lo, hi);
}

// The Campbell sweep of the stability tests: 8 speeds from 0.4 to 1.8 times the expected onset
// (so that it is bracketed and refined), the equilibrium from rest at each, two threads.
inline CampbellResult sweep_around_onset(const Model& model, double onset_hz, int modes) {
  CampbellOptions o;
  for (int i = 0; i < 8; ++i) o.speeds_hz.push_back(onset_hz * (0.4 + 0.2 * i));
  o.modal.modes = modes;
  o.threads = 2;
  return run_campbell([&](double s) { return linearize_at_equilibrium(model, s); }, o);
}

}  // namespace whirl::test
