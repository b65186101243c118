// Single-film bearing analysis (`whirl bearing`): static equilibrium of a journal in a
// stationary bore under a constant load, per speed, with the eccentricity ratio, attitude
// angle, Sommerfeld number, peak pressure, friction torque and the 8 linearized stiffness
// and damping coefficients (F = F0 - K dq - C dq', docs/design.md §2).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "film/film_model.h"

namespace whirl {

// The contact limit of the films: a thinnest film <= (1 - this) c_nom (eps >= this when
// circular) fails `whirl bearing` and flags a linearization (LinearSystem::near_contact).
constexpr double kContactEccentricityRatio = 0.99;

struct BearingAnalysisOptions {
  std::vector<double> speeds_hz;             // journal speeds, > 0, solved in this order
  double load = 0.0;                         // N, > 0: the external load on the journal
  Eigen::Vector2d load_direction{0.0, -1.0};  // (y, z) direction of that load (gravity)
  // Force residual |F_film + W| / W accepted outright. A larger one is accepted when it is
  // within the film's own accuracy there (its solve tolerance, the spread of its free
  // boundary; at most 1e-6) and Newton no longer gains on it (bearing_analysis.cc).
  double tolerance = 1e-10;
  int max_iterations = 50;   // Newton iterations per attempt
  // An equilibrium whose thinnest film is <= (1 - this) c_nom is a failure (for a circular
  // film: eps >= this); lobed films may run at |e| > c_nom where their clearance is larger.
  double max_eccentricity_ratio = kContactEccentricityRatio;
  // Central-difference step as a fraction of the thinnest film h_min (c - |e| when
  // circular; positions) and of h_min omega (velocities); see film_coefficients().
  double step_fraction = 1e-3;
  bool coefficients = true;  // also compute K and C
};

enum class BearingPointStatus {
  kConverged,
  kEccentricityLimit,  // the equilibrium (or the last iterate) is at the contact limit
  kNotConverged,       // Newton, the load continuation and their line searches failed
};

struct BearingPoint {
  double speed_hz = 0.0;
  double load_n = 0.0;
  BearingPointStatus status = BearingPointStatus::kNotConverged;
  // Why it failed: the reason, and the best iterate at the requested load (eccentricity,
  // attitude, residual); empty if converged.
  std::string message;
  int iterations = 0;   // Newton iterations, all attempts
  double force_residual = 0.0;  // |F_film + W| / W at the point reported (or the best iterate)
  // The fields below are those of the converged equilibrium (status == kConverged).
  Eigen::Vector2d eccentricity = Eigen::Vector2d::Zero();  // journal - bore centre, m
  double eccentricity_ratio = 0.0;
  // Angle from the load direction to the eccentricity, positive in the sense of rotation.
  double attitude_angle_deg = 0.0;
  double sommerfeld_number = 0.0;  // (eta N L D / W) (R / c)^2, N in rev/s
  double max_pressure_pa = 0.0;    // absolute
  double min_thickness_m = 0.0;
  double friction_torque_nm = 0.0;  // film torque on the journal about +x (< 0: drag)
  Eigen::Matrix2d stiffness = Eigen::Matrix2d::Zero();  // [[kyy, kyz], [kzy, kzz]], N/m
  Eigen::Matrix2d damping = Eigen::Matrix2d::Zero();    // N s/m
};

struct BearingAnalysisResult {
  std::vector<BearingPoint> points;  // one per speed, in the order of the options
  bool all_converged() const;
};

// Equilibrium and coefficients at every speed; a speed that fails is recorded with its
// reason and the others are still computed (each starts from the last converged one).
// Throws std::invalid_argument for bad options (no speeds, speed <= 0, load <= 0, zero
// load direction, tolerance or step fraction <= 0).
BearingAnalysisResult analyze_bearing(const FilmModel& film,
                                      const BearingAnalysisOptions& options);

struct FilmCoefficients {
  Eigen::Matrix2d stiffness = Eigen::Matrix2d::Zero();  // -dF/de, N/m
  Eigen::Matrix2d damping = Eigen::Matrix2d::Zero();    // -dF/de', N s/m
};

// Central differences of the film force on the inner surface about the state k. Steps:
// de = step_fraction h_min (c - |e| for a circular film), de' = de max(|omega_i + omega_a|,
// 1 rad/s) / 2. Scaling with the local gap keeps the truncation error ~ step_fraction^2 / 6 relative at every
// eccentricity (the force varies on the scale of the gap), while the quadrature noise of the
// film (~1e-12 relative) divided by step_fraction stays ~1e-9.
FilmCoefficients film_coefficients(const FilmModel& film, FilmWorkspace& ws,
                                   const FilmKinematics& k, double step_fraction);

}  // namespace whirl
