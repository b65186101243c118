// ReducedDae: the run-up DAE of runup.h over the free DOFs (supports eliminated). The
// layout of y = [q, v, ring speeds, ring angles], the reduced structural matrices, which
// DOFs are massless and which bearings act on them, packing, and the residual of every row
// but the massless velocities' (those come from MasslessBalance, massless_balance.h).
// Private to transient/.
#pragma once

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "model/model.h"
#include "transient/runup_perturbation.h"
#include "model/speed_profile.h"

namespace whirl {

// Free indices k whose row of mass is zero (massless DOFs), ascending.
std::vector<int> zero_mass_rows(const SparseMatrix& mass);

class ReducedDae {
 public:
  // massless_mass: put on every zero diagonal entry of M (RunupOptions::massless_mass);
  // perturbation: the seeding force, part of the external loads; threads: the bearings
  // evaluated concurrently (RunupOptions::threads).
  ReducedDae(const Model& model, const SpeedProfile& profile, double massless_mass,
             const PerturbationSpec& perturbation = {}, int threads = 1);

  const Model& model() const { return model_; }
  const SpeedProfile& profile() const { return profile_; }

  // Layout of y over free index k and ring r.
  int size() const { return 2 * num_free_ + 2 * num_rings_; }
  int num_free() const { return num_free_; }
  int num_rings() const { return num_rings_; }
  int position_index(int k) const { return k; }
  int velocity_index(int k) const { return num_free_ + k; }
  int ring_speed_index(int r) const { return 2 * num_free_ + r; }
  int ring_angle_index(int r) const { return 2 * num_free_ + num_rings_ + r; }
  // The model DOF of free index k, and the free index of a model DOF (-1: fixed).
  int dof_of(int k) const { return free_dofs_[k]; }
  int free_index(int dof) const { return free_index_[dof]; }

  // Reduced matrices P^T X P; mass includes massless_mass, physical_mass does not.
  const SparseMatrix& mass() const { return mass_; }
  const SparseMatrix& physical_mass() const { return physical_mass_; }
  const SparseMatrix& damping() const { return damping_; }
  const SparseMatrix& gyroscopic() const { return gyroscopic_; }
  const SparseMatrix& stiffness() const { return stiffness_; }

  // Free indices of the DOFs left massless (zero rows of mass()), ascending.
  const std::vector<int>& massless() const { return massless_; }
  // Whether bearing b acts on a massless DOF, and on massless (or fixed) DOFs only.
  bool on_massless(std::size_t b) const { return on_massless_[b]; }
  bool only_massless(std::size_t b) const { return !in_residual_[b]; }

  bool ring_speed_algebraic(int r) const { return !(model_.ring_inertia(r) > 0.0); }
  // 1 for differential components, 0 for algebraic ones (massless DOFs' velocities, ring
  // speeds without inertia).
  Eigen::VectorXd differential_id() const;
  // Whether IDA's local error test may leave out the algebraic components: when they are
  // all massless velocities, held by the error test on their positions (v_Z = q_Z').
  // docs/numerics.md, "Run-up: error test without the algebraic components".
  bool error_test_without_algebraic() const;

  void pack(const ModelState& s, double* y, double* yp) const;
  // The model state at time t (fixed DOFs zero); valid until the next call.
  const ModelState& state_at(double t, const double* y);
  // The state last set by state_at() (MasslessBalance sets its massless velocities).
  ModelState& state() { return state_; }
  ModelWorkspace& workspace() { return workspace_; }
  // The threads that evaluate independent bearings together, each on its own workspace.
  TaskTeam& team() { return team_; }
  void set_massless_velocities(const Eigen::VectorXd& vz);

  // Static, unbalance and perturbation loads at (t, s) into external() (and the residual's force and
  // torque reset to them).
  void external_loads(double t, const ModelState& s);
  const Eigen::VectorXd& external() const { return external_; }
  // The loads of the bearings on massless DOFs at s added to f and torque (their force
  // balance).
  void add_massless_bearing_loads(const ModelState& s, Eigen::VectorXd& f, Eigen::VectorXd& torque);
  // Every row of runup.h's DAE at (t, y, y'); the massless velocities' rows are left as the
  // DAE writes them (with M_Z = 0), for the caller to replace. Throws
  // RecoverableStepError for a non-finite trial state.
  void residual(double t, const double* y, const double* yp, double* res);
  // Which bearing's film is closed at this state (the first that throws), for messages.
  std::string closed_bearing(double t, const double* y);

 private:
  void select_free_dofs();
  void reduce_matrices(double massless_mass);
  void classify_bearings();

  const Model& model_;
  const SpeedProfile& profile_;
  RunupPerturbation perturbation_;
  ModelWorkspace workspace_;
  TaskTeam team_;
  ModelState state_;
  std::vector<int> free_dofs_, free_index_;
  int num_free_ = 0, num_rings_ = 0;
  SparseMatrix mass_, physical_mass_, damping_, gyroscopic_, stiffness_;
  Eigen::VectorXd external_, force_, torque_;
  std::vector<int> massless_;
  // Per bearing: acts on a massless DOF; loads the residual (not only massless DOFs, whose
  // rows are replaced).
  std::vector<bool> on_massless_, in_residual_;
};

}  // namespace whirl
