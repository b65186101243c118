// Model: a rotor plus its bearings, immutable and shareable between threads.
// Unknowns: q = rotor DOFs followed by (y, z) of every floating ring; the ring speeds and
// ring angles; the shaft speed is prescribed by the analysis.
//   M q'' + (D + Omega G) q' + K q = F_bearings(q, q', ring speeds, ...) + F_g + F_u(t)
//   J_R,k w_k' = torque on ring k
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string_view>
#include <vector>

#include "bearing/bearing.h"
#include "io/case_spec.h"
#include "parallel/task_team.h"
#include "rotor/rotor_model.h"

namespace whirl {

struct BearingPlacement {
  std::unique_ptr<Bearing> bearing;
  std::vector<int> dofs;  // global q indices of the local positions (journal y, z [, ring y, z])
  int ring = -1;          // index into the ring speeds, -1 without a ring
};

struct ModelState {
  Eigen::VectorXd q, v;            // positions and velocities, size num_positions
  Eigen::VectorXd ring_speed;      // rad/s, size num_rings
  Eigen::VectorXd ring_angle;      // rad
  double shaft_speed = 0.0;        // rad/s
  double shaft_angle = 0.0;        // rad
};

struct ModelWorkspace {
  std::vector<std::unique_ptr<BearingWorkspace>> bearings;
  std::vector<BearingOutput> outputs;  // per bearing: the last concurrent evaluation's
};

struct Model {
  CaseSpec spec;
  RotorModel rotor;
  int num_positions = 0;  // rotor.num_dofs + 2 * num_rings
  int num_rings = 0;
  // Structural matrices extended with the ring masses (num_positions square).
  SparseMatrix mass, damping, gyroscopic, stiffness;
  Eigen::VectorXd static_load;       // gravity on rotor and rings, N
  Eigen::VectorXd ring_inertia;      // J_R per ring, kg m^2
  std::vector<BearingPlacement> bearings;

  ModelWorkspace make_workspace() const;
  ModelState rest_state() const;  // everything centred and at rest
  // Adds the bearing forces to f (size num_positions) and the ring torques to torque; with
  // `only` (one flag per bearing), those of the flagged bearings alone.
  void add_bearing_loads(const ModelState& s, ModelWorkspace& ws, Eigen::Ref<Eigen::VectorXd> f,
                         Eigen::Ref<Eigen::VectorXd> torque) const;
  // The same for the bearings b with include[b] only (include has one entry per bearing).
  void add_bearing_loads(const ModelState& s, ModelWorkspace& ws, Eigen::Ref<Eigen::VectorXd> f,
                         Eigen::Ref<Eigen::VectorXd> torque, const std::vector<bool>& include) const;
  // The same with the bearings evaluated concurrently on `team`, each on its own workspace,
  // and summed in bearing order: the result does not depend on team.size(). Every included
  // bearing is evaluated even when one throws; then the first one's exception is rethrown.
  void add_bearing_loads(const ModelState& s, ModelWorkspace& ws, Eigen::Ref<Eigen::VectorXd> f,
                         Eigen::Ref<Eigen::VectorXd> torque, const std::vector<bool>& include,
                         TaskTeam& team) const;
  // Unbalance forces at shaft angle phi and speed omega (rad/s), added to f.
  void add_unbalance_loads(double shaft_angle, double omega, double omega_dot,
                           Eigen::Ref<Eigen::VectorXd> f) const;
};

// Throws std::invalid_argument, naming `who` and the sizes, unless q and v have
// num_positions entries and ring_speed and ring_angle num_rings.
void check_state_sizes(const Model& model, const ModelState& state, std::string_view who);

// The bearing's local input in a model state: positions and velocities of its DOFs, ring
// speed and angle, shaft speed and angle.
BearingInput bearing_input(const BearingPlacement& placement, const ModelState& state);

Model build_model(const CaseSpec& spec);

}  // namespace whirl
