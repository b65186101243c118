// Validation of the short (Ocvirk) film and of the single-film bearing analysis against the
// classical short-bearing closed forms:
//  - forces: F_r = eta w R L^3 eps^2 / (c^2 (1-eps^2)^2), F_t = pi eta w R L^3 eps /
//    (4 c^2 (1-eps^2)^1.5) (Childs 1993, "Turbomachinery Rotordynamics", Sec. 3.3; Hamrock,
//    Schmid & Jacobson 2004, "Fundamentals of Fluid Film Lubrication", Ch. 10);
//  - attitude tan(beta) = pi sqrt(1-eps^2) / (4 eps) and Sommerfeld number
//    S (L/D)^2 = (1-eps^2)^2 / (pi eps sqrt(16 eps^2 + pi^2 (1-eps^2))) (same sources);
//  - stiffness and damping coefficients K = (W/c) a_ij, C = (W/(c w)) b_ij, Friswell,
//    Penny, Garvey & Lees 2010, "Dynamics of Rotating Machines", Sec. 5.5.2 (u horizontal
//    = y, v vertical = z, the static load acting in -v);
//  - Petroff's friction torque 2 pi eta w R^3 L / c of the centred journal (Petroff 1883).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "film/short_film.h"
#include "stability/bearing_analysis.h"
#include "support/reynolds_film_case.h"
#include "support/short_bearing_stability.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
// The short film of the stability tests (short_bearing_stability.h): L/D = 0.25.
constexpr test::ShortBearingGeometry kGeometry;
constexpr double kR = kGeometry.radius, kL = kGeometry.length, kC = kGeometry.clearance,
                 kEta = kGeometry.viscosity;
constexpr double kSpeedHz = 100.0;
constexpr double kOmega = 2.0 * kPi * kSpeedHz;

FilmSpec spec() { return test::short_film(kGeometry); }

double radial_force(double eps) {
  return kEta * kOmega * kR * std::pow(kL, 3) * eps * eps / (kC * kC * std::pow(1 - eps * eps, 2));
}
double tangential_force(double eps) {
  return kPi * kEta * kOmega * kR * std::pow(kL, 3) * eps /
         (4 * kC * kC * std::pow(1 - eps * eps, 1.5));
}
double load_capacity(double eps) { return std::hypot(radial_force(eps), tangential_force(eps)); }

// A circular short film is integrated in closed form (short_film.cc), exact up to rounding,
// which the factors (1 - eps^2)^-5/2 amplify to ~1e-14 of the load at eps = 0.95 (measured);
// 1e-12 leaves room for other compilers and still fails on any wrong term.
constexpr double kForceTolerance = 1e-12;

TEST(ShortBearingValidation, OcvirkForces) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  for (double eps : {0.05, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95}) {
    for (double psi : {-1.2, 0.0, 2.5}) {
      const FilmKinematics k = test::displaced(spec(), eps, psi, kOmega);
      const Eigen::Vector2d f = test::radial_tangential(k, film.compute(k, *ws).force_on_inner);
      // The film pushes the journal back toward the centre and forward in the sense of rotation.
      EXPECT_NEAR(f(0), -radial_force(eps), kForceTolerance * load_capacity(eps)) << "eps " << eps;
      EXPECT_NEAR(f(1), tangential_force(eps), kForceTolerance * load_capacity(eps)) << "eps " << eps;
    }
  }
}

// The same force comes from any split of Omega = omega_i + omega_a (eq. 3 depends on the
// sum only when the film is circular and the journal does not move).
TEST(ShortBearingValidation, ForceDependsOnSumOfSurfaceSpeeds) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics a;
  a.eccentricity = {0.3 * kC, -0.4 * kC};
  a.omega_inner = kOmega;
  FilmKinematics b = a;
  b.omega_inner = 0.3 * kOmega;
  b.omega_outer = 0.7 * kOmega;
  EXPECT_NEAR((film.compute(a, *ws).force_on_inner - film.compute(b, *ws).force_on_inner).norm(),
              0.0, kForceTolerance * load_capacity(0.5));
}

TEST(ShortBearingValidation, PetroffTorqueOfCentredJournal) {
  const ShortFilm film(spec());
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.omega_inner = kOmega;
  const FilmLoads loads = film.compute(k, *ws);
  const double petroff = 2 * kPi * kEta * kOmega * std::pow(kR, 3) * kL / kC;
  // Drag on the journal (opposes its rotation), the same torque drives the bore.
  EXPECT_NEAR(loads.torque_on_inner, -petroff, 1e-12 * petroff);
  EXPECT_NEAR(loads.torque_on_outer, petroff, 1e-12 * petroff);
}

BearingAnalysisOptions options_for(double eps) {
  BearingAnalysisOptions o;
  o.speeds_hz = {kSpeedHz};
  o.load = load_capacity(eps);
  return o;
}

// Equilibrium under the closed-form load capacity of eps: the analysis must recover eps,
// the attitude angle and the Sommerfeld number. The residual tolerance 1e-10 of the load and
// the force accuracy 1e-12 bound the eccentricity error by ~1e-10 / (dW/deps eps / W) < 1e-8.
TEST(ShortBearingValidation, EquilibriumAttitudeAndSommerfeld) {
  const ShortFilm film(spec());
  for (double eps : {0.1, 0.3, 0.5, 0.7, 0.8, 0.9}) {
    const BearingAnalysisResult r = analyze_bearing(film, options_for(eps));
    ASSERT_EQ(r.points.size(), 1u);
    const BearingPoint& p = r.points[0];
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << p.message;
    EXPECT_NEAR(p.eccentricity_ratio, eps, 1e-8);
    const double attitude = std::atan(kPi * std::sqrt(1 - eps * eps) / (4 * eps)) * 180 / kPi;
    EXPECT_NEAR(p.attitude_angle_deg, attitude, 1e-6);
    const double s_ld2 = std::pow(1 - eps * eps, 2) /
                         (kPi * eps * std::sqrt(16 * eps * eps + kPi * kPi * (1 - eps * eps)));
    const double l_over_d = kL / (2 * kR);
    EXPECT_NEAR(p.sommerfeld_number * l_over_d * l_over_d, s_ld2, 1e-8 * s_ld2);
    // The journal sits below the centre and toward +y (rotation from +y to +z, load -z).
    EXPECT_GT(p.eccentricity.x(), 0.0);
    EXPECT_LT(p.eccentricity.y(), 0.0);
  }
}

// Friswell et al. (2010), Sec. 5.5.2: short-bearing coefficients in terms of eps
// (short_bearing_stability.h).
Eigen::Matrix2d friswell_stiffness(double eps, double load) {
  return load / kC * test::short_bearing_coefficients(eps).a;
}

Eigen::Matrix2d friswell_damping(double eps, double load) {
  return load / (kC * kOmega) * test::short_bearing_coefficients(eps).b;
}

// Central differences with the step 1e-3 (c - |e|): truncation ~(1e-3)^2 / 6 ~ 2e-7 relative
// to the largest coefficient, rounding ~1e-14 / 1e-3; 1e-5 of the largest entry is
// well inside the 0.5 % required (and is not met by a sign or factor error in any entry;
// K_yz passes through zero near eps = 0.66, hence the scale by the largest entry).
constexpr double kCoefficientTolerance = 1e-5;

TEST(ShortBearingValidation, StiffnessAndDampingMatchFriswell) {
  const ShortFilm film(spec());
  for (double eps = 0.1; eps < 0.801; eps += 0.1) {
    const BearingAnalysisResult r = analyze_bearing(film, options_for(eps));
    const BearingPoint& p = r.points.at(0);
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << p.message;
    const Eigen::Matrix2d k_ref = friswell_stiffness(eps, p.load_n);
    const Eigen::Matrix2d c_ref = friswell_damping(eps, p.load_n);
    const double k_scale = k_ref.cwiseAbs().maxCoeff(), c_scale = c_ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(p.stiffness(i, j), k_ref(i, j), kCoefficientTolerance * k_scale)
            << "K(" << i << "," << j << ") at eps " << eps;
        EXPECT_NEAR(p.damping(i, j), c_ref(i, j), kCoefficientTolerance * c_scale)
            << "C(" << i << "," << j << ") at eps " << eps;
      }
    }
  }
}

// Rotating the load direction by beta rotates the equilibrium by beta and the coefficient
// matrices to Q K Q^T (the circular film is isotropic).
TEST(ShortBearingValidation, RotatingTheLoadRotatesTheSolution) {
  const ShortFilm film(spec());
  BearingAnalysisOptions o = options_for(0.6);
  const BearingPoint ref = analyze_bearing(film, o).points.at(0);
  ASSERT_EQ(ref.status, BearingPointStatus::kConverged) << ref.message;
  for (double beta : {0.5 * kPi, 2.0, -2.8}) {
    const Eigen::Matrix2d q = Eigen::Rotation2Dd(beta).toRotationMatrix();
    o.load_direction = q * Eigen::Vector2d(0.0, -1.0);
    const BearingPoint p = analyze_bearing(film, o).points.at(0);
    ASSERT_EQ(p.status, BearingPointStatus::kConverged) << p.message;
    EXPECT_NEAR((p.eccentricity - q * ref.eccentricity).norm(), 0.0, 1e-8 * kC);
    EXPECT_NEAR(p.attitude_angle_deg, ref.attitude_angle_deg, 1e-6);
    const Eigen::Matrix2d k_rot = q * ref.stiffness * q.transpose();
    const Eigen::Matrix2d c_rot = q * ref.damping * q.transpose();
    EXPECT_LT((p.stiffness - k_rot).norm(), 1e-5 * ref.stiffness.norm());
    EXPECT_LT((p.damping - c_rot).norm(), 1e-5 * ref.damping.norm());
  }
}

// Too high a load: the journal runs to the wall, recorded as a failed speed while the
// other speeds are still solved. The load is the closed-form capacity at eps = 0.7 and
// 100 Hz; W is proportional to the speed, so at 100 Hz W(0.7)/W(eps) the equilibrium lies
// at eps: 0.995 (beyond the 0.99 limit) and 0.985 (a hard but valid equilibrium).
TEST(ShortBearingValidation, OverloadIsAFailedSpeedNotAnAbort) {
  const ShortFilm film(spec());
  BearingAnalysisOptions o;
  o.load = load_capacity(0.7);
  const double beyond = kSpeedHz * load_capacity(0.7) / load_capacity(0.995);
  const double near = kSpeedHz * load_capacity(0.7) / load_capacity(0.985);
  o.speeds_hz = {kSpeedHz, beyond, near, kSpeedHz};
  const BearingAnalysisResult r = analyze_bearing(film, o);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_EQ(r.points[0].status, BearingPointStatus::kConverged) << r.points[0].message;
  EXPECT_EQ(r.points[1].status, BearingPointStatus::kEccentricityLimit);
  EXPECT_NE(r.points[1].message.find(fmt::format("speed {:g} Hz", beyond)), std::string::npos)
      << r.points[1].message;
  EXPECT_EQ(r.points[2].status, BearingPointStatus::kConverged) << r.points[2].message;
  EXPECT_NEAR(r.points[2].eccentricity_ratio, 0.985, 1e-7);
  EXPECT_EQ(r.points[3].status, BearingPointStatus::kConverged) << r.points[3].message;
  EXPECT_NEAR(r.points[3].eccentricity_ratio, 0.7, 1e-8);
  EXPECT_FALSE(r.all_converged());
}

}  // namespace
}  // namespace whirl
