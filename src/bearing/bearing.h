// The one small interface every bearing implements (linear, journal, floating ring).
// A bearing sees a local state: the journal's lateral position (y, z) and, for a floating
// ring, the ring's (y, z), their velocities, the ring speed and angle, and the shaft speed
// and angle. It returns the forces on those local DOFs and the torque on its ring.
// Coefficients (Jacobians) default to central finite differences of evaluate().
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "io/case_spec.h"

namespace whirl {

constexpr int kMaxBearingPositions = 4;
using BearingVector = Eigen::Matrix<double, kMaxBearingPositions, 1>;

struct BearingInput {
  BearingVector position = BearingVector::Zero();  // journal y, z [, ring y, z], m
  BearingVector velocity = BearingVector::Zero();  // m/s
  double ring_speed = 0.0;   // rad/s
  double ring_angle = 0.0;   // rad
  double shaft_speed = 0.0;  // rad/s
  double shaft_angle = 0.0;  // rad
};

struct BearingOutput {
  BearingVector force = BearingVector::Zero();  // on journal y, z [, ring y, z], N
  double ring_torque = 0.0;                     // on the ring about +x, N m
  // Diagnostics per film (journal: one film; floating ring: inner, outer).
  double eccentricity_ratio[2] = {0.0, 0.0};
  double friction_torque[2] = {0.0, 0.0};  // on the inner surface of each film, N m
  double max_pressure[2] = {0.0, 0.0};
  double min_thickness[2] = {0.0, 0.0};  // thinnest film, m
};

// Jacobians of the local outputs (forces, then the ring torque if any) with respect to
// the local inputs; sign convention F = F0 - K dq - C dq_dot (docs/design.md §2), so
// stiffness = -dF/dq, damping = -dF/dq_dot, and ring_speed column = -dF/d(ring speed).
// The shaft speed is a parameter (set by the speed profile), not a DOF: no column.
struct BearingCoefficients {
  Eigen::MatrixXd stiffness;   // (n_out x n_pos)
  Eigen::MatrixXd damping;     // (n_out x n_pos)
  Eigen::VectorXd ring_speed;  // (n_out), empty without a ring
  Eigen::VectorXd ring_angle;  // (n_out): -dF/d(ring angle) (ring profiles), empty without ring
};

enum class Differences { kCentral, kForward };

class BearingWorkspace {
 public:
  virtual ~BearingWorkspace() = default;
};

class Bearing {
 public:
  virtual ~Bearing() = default;
  const std::string& name() const { return name_; }
  virtual int num_positions() const = 0;  // 2, or 4 with a ring
  virtual bool has_ring() const = 0;
  virtual double ring_polar_inertia() const { return 0.0; }
  virtual double ring_mass() const { return 0.0; }
  // Whether the loads depend on the ring angle (a profile machined into the ring turns with
  // it); otherwise that Jacobian column is exactly zero, not finite-difference noise, which
  // would turn the ring's free rotation into a spurious slightly unstable eigenvalue.
  virtual bool loads_depend_on_ring_angle() const { return false; }
  // Radial clearance of each film (for step sizes, thresholds and plots), m.
  virtual std::vector<double> clearances() const = 0;

  virtual std::unique_ptr<BearingWorkspace> make_workspace() const = 0;
  // Throws FilmClosedError (film/film_model.h) naming the bearing where a film closes.
  virtual BearingOutput evaluate(const BearingInput& in, BearingWorkspace& ws) const = 0;
  // Whether evaluate() would find every film open (h > 0 everywhere) at this state, from
  // the geometry alone. Without an override: only a bearing without films.
  virtual bool films_open(const BearingInput& /*in*/) const { return clearances().empty(); }
  // Finite differences of evaluate(), step scaled with the smallest clearance: central
  // (truncation ~1e-8 of the force scale, for the stability analysis) or forward (half the
  // evaluations, truncation ~1e-4: enough for a Newton matrix such as the run-up's).
  virtual BearingCoefficients coefficients(const BearingInput& in, BearingWorkspace& ws,
                                           Differences differences = Differences::kCentral) const;
  // What evaluate() cannot resolve at this state, per output (|force| N, |ring torque| N m):
  // the force of the films' solve tolerances, or twice the spread between the solve warm
  // started from ws and one from a fresh workspace (a cavitating film's free boundary may
  // settle a cell apart), whichever is larger. Zero for a bearing without films.
  BearingOutput resolution(const BearingInput& in, BearingWorkspace& ws) const;

 protected:
  explicit Bearing(std::string name) : name_(std::move(name)) {}
  // The films' solve-tolerance loads (film_tolerance_force()) on each output, given the
  // loads evaluate() returned; none without films.
  virtual BearingOutput tolerance_loads(const BearingOutput& /*loads*/) const { return {}; }

 private:
  std::string name_;
};

std::unique_ptr<Bearing> make_bearing(const BearingSpec& spec);

// Finite-difference steps for film loads, shared by Bearing::coefficients() and the
// run-up's force balance of massless DOFs: a position step of 1e-4 of the clearance c, and
// the velocity step that perturbs the film as much: the squeeze term e'/c balances the
// wedge term Omega e/c at e' = Omega e, so the velocity step is the position step times
// the shaft speed Omega (rad/s; at least 1 rad/s, which keeps it defined at rest).
double film_position_step(double clearance);
double film_velocity_step(double clearance, double shaft_speed);

}  // namespace whirl
