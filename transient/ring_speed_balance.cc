// The floating rings' nested torque balance; see ring_speed_balance.h.
#include "transient/ring_speed_balance.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "model/model.h"
#include "transient/recoverable_step_error.h"

namespace whirl {
namespace {

// Secant steps at most: from IDA's iterates the balance takes one or two.
constexpr int kMaxIterations = 30;
// The difference step of the first slope, relative to the surface speeds: Bearing::coefficients'
// ring-speed step (the film loads are linear in them up to cavitation).
constexpr double kRelativeSpeedStep = 1e-4;

}  // namespace

RingSpeedBalance::RingSpeedBalance(ReducedDae& dae, const RunupTolerances& tolerances, double accuracy)
    : dae_(dae), rtol_(tolerances.rtol()), accuracy_(accuracy) {
  const Model& model = dae.model();
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const int r = model.bearings[b].ring;
    if (r < 0 || !dae.ring_speed_nested(r)) continue;
    NestedRing n;
    n.ring = r;
    n.bearing = b;
    rings_.push_back(n);
  }
  atol_ = tolerances.ring_speed();
}

void RingSpeedBalance::set_slope(int r, double slope) {
  for (NestedRing& n : rings_)
    if (n.ring == r && slope < 0.0) n.slope = slope;
}

void RingSpeedBalance::solve(double t) {
  for (NestedRing& r : rings_) {
    solve_ring(t, r);
    dae_.state().ring_speed(r.ring) = r.speed;
  }
}

// The torque falls with the ring speed (the outer film drags, the inner one drives less):
// a slope that does not is solver noise over a tiny step and is not carried.
double RingSpeedBalance::difference_slope(NestedRing& r, BearingInput in, double torque) {
  const BearingPlacement& p = dae_.model().bearings[r.bearing];
  const double step = kRelativeSpeedStep * std::max({std::abs(in.shaft_speed), std::abs(in.ring_speed), 1.0});
  in.ring_speed += step;
  const BearingOutput plus = p.bearing->evaluate(in, *dae_.workspace().bearings[r.bearing]);
  ++statistics_.evaluations;
  return (plus.ring_torque - torque) / step;
}

// Secant iteration from the state's ring speed; w* = w - T(w) / slope is accepted once that
// step is within the accuracy, and the loads are those at w (their change over the step is
// the accuracy's share of IDA's tolerance).
void RingSpeedBalance::solve_ring(double t, NestedRing& r) {
  const BearingPlacement& p = dae_.model().bearings[r.bearing];
  BearingWorkspace& ws = *dae_.workspace().bearings[r.bearing];
  BearingInput in = bearing_input(p, dae_.state());
  ++statistics_.solves;
  double previous_speed = 0.0, previous_torque = 0.0;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    r.loads = p.bearing->evaluate(in, ws);
    ++statistics_.evaluations;
    const double torque = r.loads.ring_torque;
    if (iteration > 0) {
      const double secant = (torque - previous_torque) / (in.ring_speed - previous_speed);
      if (secant < 0.0 && std::isfinite(secant)) r.slope = secant;
    }
    if (!(r.slope < 0.0)) r.slope = difference_slope(r, in, torque);
    if (!(r.slope < 0.0)) {
      ++statistics_.failures;
      throw RecoverableStepError(fmt::format(
          "ring speed of bearing '{}' at t = {:.6g} s: the torque does not fall with the ring speed",
          p.bearing->name(), t));
    }
    const double step = -torque / r.slope;
    const double tolerance = accuracy_ * (atol_ + rtol_ * std::abs(in.ring_speed));
    if (std::abs(step) <= tolerance) {
      r.speed = in.ring_speed + step;
      return;
    }
    previous_speed = in.ring_speed;
    previous_torque = torque;
    in.ring_speed += step;
  }
  ++statistics_.failures;
  throw RecoverableStepError(fmt::format("ring-speed balance of bearing '{}' did not converge at t = {:.6g} s",
                                         p.bearing->name(), t));
}

}  // namespace whirl
