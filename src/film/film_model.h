// The one small interface every film model implements (short, long, reynolds): loads on
// both surfaces of a fluid film from its kinematic state. Paper Sec. 2.4, docs/design.md §4.3.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>

#include "io/case_spec.h"

namespace whirl {

// Kinematic state of one film. The inner surface is the journal (shaft or ring OD), the
// outer surface is the bore (ring bore or housing). Angles are the rotation angles of the
// surfaces about +x; a profile rotates with the angle of the surface that carries it.
struct FilmKinematics {
  Eigen::Vector2d eccentricity = Eigen::Vector2d::Zero();  // inner centre - outer centre, m
  Eigen::Vector2d eccentricity_rate = Eigen::Vector2d::Zero();  // m/s
  double omega_inner = 0.0;  // rad/s
  double omega_outer = 0.0;  // rad/s
  double angle_inner = 0.0;  // rad
  double angle_outer = 0.0;  // rad
};

struct FilmLoads {
  Eigen::Vector2d force_on_inner = Eigen::Vector2d::Zero();  // N; the outer gets minus this
  double torque_on_inner = 0.0;  // N m about +x (friction torque on the journal)
  double torque_on_outer = 0.0;  // N m about +x (friction torque on the bore)
  double max_pressure = 0.0;     // Pa, absolute
  double min_thickness = 0.0;    // m
  double eccentricity_ratio = 0.0;  // |e| / c_nom
};

// A film that closes (h <= 0 somewhere) cannot be integrated: say where.
class FilmClosedError : public std::runtime_error {
 public:
  FilmClosedError(const std::string& what, double eccentricity_ratio)
      : std::runtime_error(what), eccentricity_ratio_(eccentricity_ratio) {}
  double eccentricity_ratio() const { return eccentricity_ratio_; }

 private:
  double eccentricity_ratio_;
};

// Per-thread mutable state of a film model (pressure field for warm starts, factorization).
class FilmWorkspace {
 public:
  virtual ~FilmWorkspace() = default;
};

class FilmModel {
 public:
  virtual ~FilmModel() = default;
  // Throws FilmClosedError where the film thickness is <= 0 anywhere.
  virtual FilmLoads compute(const FilmKinematics& k, FilmWorkspace& ws) const = 0;
  virtual std::unique_ptr<FilmWorkspace> make_workspace() const = 0;
  virtual const FilmSpec& spec() const = 0;
  // Accuracy of the film's own pressure solve, relative to max|p - p_ambient| (the Reynolds
  // film's stopping rule, reynolds_film.h), for callers' acceptance tests; 0 for the
  // closed-form films, exact to rounding.
  virtual double solve_tolerance() const { return 0.0; }
};

std::unique_ptr<FilmModel> make_film_model(const FilmSpec& spec);

}  // namespace whirl
