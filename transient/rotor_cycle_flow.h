// RotorCycleFlow: the run-up DAE (runup.h, the same RunupProblem residual and IDA session) at
// a constant shaft speed, as an AutonomousFlow (stability/periodic_orbit.h) over its
// differential state: the free positions, the velocities of DOFs with mass and the speeds of
// rings with inertia. The algebraic components (massless velocities, ring speeds without
// inertia) follow from IDACalcIC at each start; ring angles are left out (they grow without
// bound and enter no circular film). The model must have no unbalance: the system is then
// autonomous (gravity and static loads stay). The parameter is the shaft speed in Hz.
#pragma once

#include <memory>
#include <vector>

#include "model/model.h"
#include "stability/periodic_orbit.h"
#include "model/speed_profile.h"

namespace whirl {

class RunupProblem;

struct RotorFlowOptions {
  // IDA's tolerances for the shooting: tighter than a run-up's, because the monodromy
  // differences two integrations (docs/numerics.md, "Periodic orbits by shooting").
  double rtol = 1e-9;
  double atol = 1e-13;  // m, scaled per DOF kind as in a run-up (runup_tolerances.h)
  // Tolerances of a settle (trajectory with coarse = true): a run-up's, since a settle
  // only has to come near the cycle.
  double settle_rtol = 1e-6;
  double settle_atol = 1e-9;  // m
  // IDA's step bound as a fraction of the integrated time (at least this many steps).
  int min_steps = 50;
};

class RotorCycleFlow : public AutonomousFlow {
 public:
  // Throws std::invalid_argument when the model has an unbalance or speed_hz <= 0.
  RotorCycleFlow(const Model& model, double speed_hz, const RotorFlowOptions& options = {});
  ~RotorCycleFlow() override;

  const Model& model() const { return model_; }
  int dimension() const override { return static_cast<int>(y_index_.size()); }
  Eigen::VectorXd scale() const override;
  double parameter() const override { return speed_hz_; }
  void set_parameter(double speed_hz) override;
  void advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end, Eigen::VectorXd& rate_end) override;

  // The model states at count + 1 equally spaced times over [0, duration] from x0, with the
  // settle tolerances if coarse. Throws FlowError when the integration fails.
  std::vector<ModelState> trajectory(const Eigen::VectorXd& x0, double duration, int count, bool coarse = false);

  Eigen::VectorXd reduce(const ModelState& s) const;
  // The model state of x; algebraic components as last integrated (a start guess for IDA).
  ModelState expand(const Eigen::VectorXd& x) const;
  // The component of x holding the position (velocity) of model DOF `dof`; -1 if none.
  int position_component(int dof) const;
  int velocity_component(int dof) const;
  // The smallest film clearance of the model (the position scale), m.
  double clearance() const { return clearance_; }

 private:
  void rebuild(bool coarse = false);
  // Integrates from x0 to each output time; calls visit(k, y, yp) there.
  template <class Visit>
  void integrate(const Eigen::VectorXd& x0, const std::vector<double>& outputs, bool coarse, Visit&& visit);

  const Model& model_;
  RotorFlowOptions options_;
  double speed_hz_ = 0.0;
  std::unique_ptr<SpeedProfile> profile_;
  std::unique_ptr<RunupProblem> problem_;
  std::vector<int> y_index_;  // index in the run-up's y of each component of x
  double clearance_ = 0.0;
  ModelState last_;  // the end of the last integration: its algebraic components
  double last_time_ = 0.0;  // and its time, where the next one starts
  bool coarse_ = false;     // the problem has the settle tolerances
};

}  // namespace whirl
