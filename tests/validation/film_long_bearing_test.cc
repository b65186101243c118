// Validation of the long (Sommerfeld) film against the classical infinitely-long-bearing
// closed forms (Hamrock, Schmid & Jacobson 2004, "Fundamentals of Fluid Film Lubrication",
// Ch. 10 (half-Sommerfeld / Guembel solution) and Ch. 11 (squeeze film journal bearing);
// Childs 1993, "Turbomachinery Rotordynamics", Sec. 3.3):
//  - steady half-Sommerfeld forces W_r = 12 eta w R^3 L eps^2 / (c^2 (2+eps^2)(1-eps^2)),
//    W_t = 6 pi eta w R^3 L eps / (c^2 (2+eps^2) sqrt(1-eps^2)), hence the attitude
//    tan(beta) = pi sqrt(1-eps^2) / (2 eps) and the Sommerfeld number
//    S = (2+eps^2)(1-eps^2) / (6 pi eps sqrt(4 eps^2 + pi^2 (1-eps^2)));
//  - pure radial squeeze (no rotation), full film: W = 12 pi eta R^3 L e' / (c^3 (1-eps^2)^1.5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "film/long_film.h"
#include "stability/bearing_analysis.h"
#include "support/film_spec.h"
#include "support/reynolds_film_case.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.02, kL = 0.08, kC = 50e-6, kEta = 0.01;
constexpr double kSpeedHz = 100.0;
constexpr double kOmega = 2.0 * kPi * kSpeedHz;

FilmSpec spec() { return test::plain_film(kR, kL, kC, kEta, FilmModelKind::kLong); }

double radial_force(double eps) {
  return 12 * kEta * kOmega * std::pow(kR, 3) * kL * eps * eps /
         (kC * kC * (2 + eps * eps) * (1 - eps * eps));
}
double tangential_force(double eps) {
  return 6 * kPi * kEta * kOmega * std::pow(kR, 3) * kL * eps /
         (kC * kC * (2 + eps * eps) * std::sqrt(1 - eps * eps));
}
double load_capacity(double eps) { return std::hypot(radial_force(eps), tangential_force(eps)); }

// Quadrature accuracy of the pi-film integration (~1e-12), with room for rounding.
constexpr double kForceTolerance = 1e-9;

TEST(LongBearingValidation, HalfSommerfeldForces) {
  const LongFilm film(spec());
  auto ws = film.make_workspace();
  for (double eps : {0.05, 0.3, 0.6, 0.8, 0.95}) {
    const FilmKinematics k = test::displaced(spec(), eps, 0.4, kOmega);
    const Eigen::Vector2d f = test::radial_tangential(k, film.compute(k, *ws).force_on_inner);
    EXPECT_NEAR(f(0), -radial_force(eps), kForceTolerance * load_capacity(eps)) << eps;
    EXPECT_NEAR(f(1), tangential_force(eps), kForceTolerance * load_capacity(eps)) << eps;
  }
}

// Equilibrium under the closed-form capacity; tolerances as in the short-bearing test.
TEST(LongBearingValidation, EquilibriumAttitudeAndSommerfeld) {
  const LongFilm film(spec());
  for (double eps : {0.1, 0.4, 0.7, 0.9}) {
    BearingAnalysisOptions o;
    o.speeds_hz = {kSpeedHz};
    o.load = load_capacity(eps);
    const BearingPoint p = analyze_bearing(film, o).points.at(0);
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << p.message;
    EXPECT_NEAR(p.eccentricity_ratio, eps, 1e-8);
    const double attitude = std::atan(kPi * std::sqrt(1 - eps * eps) / (2 * eps)) * 180 / kPi;
    EXPECT_NEAR(p.attitude_angle_deg, attitude, 1e-6);
    const double s = (2 + eps * eps) * (1 - eps * eps) /
                     (6 * kPi * eps * std::sqrt(4 * eps * eps + kPi * kPi * (1 - eps * eps)));
    EXPECT_NEAR(p.sommerfeld_number, s, 1e-8 * s);
  }
}

// Pure squeeze toward the bore: the whole film is above ambient (p = 0 at the thickest
// film), no cavitation, the classical full-film force, opposing the motion.
TEST(LongBearingValidation, PureSqueezeForce) {
  const LongFilm film(spec());
  auto ws = film.make_workspace();
  const double rate = 0.01;  // m/s
  for (double eps : {0.1, 0.5, 0.9}) {
    FilmKinematics k;
    k.eccentricity = {0.0, -eps * kC};
    k.eccentricity_rate = {0.0, -rate};
    const FilmLoads loads = film.compute(k, *ws);
    const double w = 12 * kPi * kEta * std::pow(kR, 3) * kL * rate /
                     (std::pow(kC, 3) * std::pow(1 - eps * eps, 1.5));
    EXPECT_NEAR(loads.force_on_inner.y(), w, kForceTolerance * w) << eps;
    EXPECT_NEAR(loads.force_on_inner.x(), 0.0, kForceTolerance * w) << eps;
  }
}

}  // namespace
}  // namespace whirl
