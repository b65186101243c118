// RingSpeedBalance: the speeds w*_r of the floating rings without polar inertia, solving
// each ring's torque balance T_r(w) = 0 at the rest of a trial state of the run-up by a
// nested secant iteration on the scalar w, with the slope dT/dw carried between calls;
// the loads of their bearings at w*. Nested rather than left to IDA: docs/numerics.md,
// "Run-up: nested ring-speed balance". Private to transient/.
#pragma once

#include <cstddef>
#include <vector>

#include "bearing/bearing.h"
#include "transient/reduced_dae.h"
#include "transient/runup_tolerances.h"

namespace whirl {

struct RingBalanceStatistics {
  long solves = 0;       // ring balances solved (one per nested ring and residual)
  long evaluations = 0;  // bearing evaluations, the first at IDA's ring speed included
  long failures = 0;     // balances without a solution (IDA retreats)
};

class RingSpeedBalance {
 public:
  // Accuracy of w* as a fraction of IDA's ring-speed tolerance: as the massless balance
  // (massless_balance.h), a third of IDA's own Newton tolerance, so that the nested
  // solve's error never decides IDA's error test.
  static constexpr double kDefaultAccuracy = 0.1;
  RingSpeedBalance(ReducedDae& dae, const RunupTolerances& tolerances, double accuracy = kDefaultAccuracy);

  bool empty() const { return rings_.empty(); }
  // w* of every nested ring (ReducedDae::ring_speed_nested) at dae.state(), started from
  // its ring speed there, and written into it. Throws RecoverableStepError (t only for
  // the message) when a balance does not converge, FilmClosedError when a film closes.
  void solve(double t);
  // The nested rings and their bearings' loads at the last solve()'s w*.
  std::size_t size() const { return rings_.size(); }
  int ring(std::size_t i) const { return rings_[i].ring; }
  std::size_t bearing(std::size_t i) const { return rings_[i].bearing; }
  double speed(std::size_t i) const { return rings_[i].speed; }
  const BearingOutput& loads(std::size_t i) const { return rings_[i].loads; }
  // dT/dw of ring r from a Jacobian (RunupJacobian::ring_torque_slope), for the next solves.
  void set_slope(int r, double slope);
  const RingBalanceStatistics& statistics() const { return statistics_; }

 private:
  struct NestedRing {
    int ring = -1;
    std::size_t bearing = 0;
    double slope = 0.0;  // dT/dw carried between solves (N m s; 0: none yet)
    double speed = 0.0;  // w*, rad/s
    BearingOutput loads;
  };
  void solve_ring(double t, NestedRing& r);
  double difference_slope(NestedRing& r, BearingInput in, double torque);

  ReducedDae& dae_;
  double atol_ = 0.0, rtol_ = 0.0, accuracy_ = 0.0;
  std::vector<NestedRing> rings_;
  RingBalanceStatistics statistics_;
};

}  // namespace whirl
