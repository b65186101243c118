// MasslessBalance: the velocities v*_Z of the massless DOFs (zero rows of M) at a trial
// state of the run-up, solving their force balance
//   g(v_Z) = [(D + Omega G) v + K q - F]_Z = 0
// by a nested damped Newton iteration with a chord matrix carried between calls (central
// differences by column colours, Schubert's sparse secant updates, turned with the film
// journals' eccentricity), started from the last solutions extrapolated in the journals'
// frames. Nested rather than left to IDA: docs/numerics.md, "Run-up: why the massless
// balance is nested". Private to transient/.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "transient/recorder.h"
#include "transient/reduced_dae.h"
#include "transient/runup_tolerances.h"

namespace whirl {

struct MasslessStatistics {
  long iterations = 0;  // Newton steps
  long balances = 0;    // evaluations of g (each evaluates the bearings on them once)
  long jacobians = 0;   // difference Jacobians (a few balances each)
};

class MasslessBalance {
 public:
  // Accuracy of v*_Z as a fraction of IDA's velocity tolerance: by default a third of IDA's
  // own Newton tolerance, so the nested solve's error never decides IDA's error test. Looser
  // values change the whip orbit (docs/numerics.md, "Run-up: massless balance accuracy").
  static constexpr double kDefaultAccuracy = 0.1;
  MasslessBalance(ReducedDae& dae, const RunupTolerances& tolerances, double accuracy = kDefaultAccuracy);

  bool empty() const { return dae_.massless().empty(); }
  // v*_Z at (t, y), ReducedDae::external_loads() taken at t first; also left in
  // dae.state()'s velocities. Throws RecoverableStepError when there is no solution near
  // the start.
  Eigen::VectorXd solve(double t, const double* y);
  // The massless rows of (D + Omega G) v + K q minus the external loads at y
  // (external_loads() first), per massless DOF: what the bearings on them carry.
  Eigen::VectorXd structural_load(const double* y) const;
  // The forces of the bearings whose DOFs are all massless, loaded by no other bearing and
  // without structural damping among the massless velocities, from their balance at
  // (t, y); empty for the other bearings (docs/numerics.md, "Run-up: recorded forces of
  // balanced journals").
  KnownBearingForces balanced_forces(double t, const double* y);
  const MasslessStatistics& statistics() const { return statistics_; }

 private:
  // A massless journal in a film: its y and z among the massless DOFs, the free indices of
  // the ring's y and z (-1: none; the film's eccentricity is journal minus ring).
  struct FilmJournal {
    int y, z, ring_y, ring_z;
  };
  // A solution of the balance at time t with the journals' angles at its y.
  struct Solution {
    double t = 0.0;
    Eigen::VectorXd v;
    std::vector<double> angles;
  };
  struct Iteration;  // one solve()'s working values (massless_balance.cc)

  void classify_bearings();
  void find_coupling_and_colours();
  void find_film_journals();

  std::vector<double> journal_angles(const double* y) const;
  Eigen::VectorXd turned(Eigen::VectorXd v, const std::vector<double>& angle) const;
  Eigen::VectorXd start(double t, const Eigen::VectorXd& vz0, const std::vector<double>& angles);
  Eigen::VectorXd balance(const Eigen::VectorXd& vz, const Eigen::VectorXd& vz0, const Eigen::VectorXd& base_load);

  Iteration begin(double t, const double* y);
  bool prepare_slope(Iteration& iterate);
  void turn_slope(const std::vector<double>& angles);
  void differentiate(Iteration& iterate);
  void secant_update(const Eigen::VectorXd& dv, const Eigen::VectorXd& dg);
  bool chord_step(Iteration& iterate, const Eigen::FullPivLU<Eigen::MatrixXd>& lu, const Eigen::VectorXd& dv,
                  double size);
  bool damped_step(Iteration& iterate, const Eigen::FullPivLU<Eigen::MatrixXd>& lu, const Eigen::VectorXd& dv,
                   double size);
  [[noreturn]] void fail(const std::string& message);

  ReducedDae& dae_;
  const RunupTolerances& tolerances_;
  double accuracy_;
  std::vector<bool> balanced_;           // per bearing: balanced_forces() knows its force
  double film_clearance_ = 0.0;          // smallest film clearance on the massless DOFs, m
  Eigen::MatrixXd structural_damping_, structural_gyroscopic_;  // (D)_ZZ, (G)_ZZ
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> coupling_;  // nonzeros of dg/dv_Z
  std::vector<std::vector<int>> colours_;  // columns differentiated together
  std::vector<FilmJournal> film_journals_;
  Eigen::MatrixXd slope_;                 // dg/dv_Z of the last solve (empty: none)
  std::vector<double> slope_angles_;      // the film journals' angles it was taken at
  Solution last_solution_;
  std::deque<Solution> accepted_;         // the last accepted times', in the journals' frames
  Eigen::VectorXd bearing_force_, bearing_torque_;  // workspaces of balance()
  MasslessStatistics statistics_;
};

}  // namespace whirl
