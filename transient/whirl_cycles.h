// Whirl limit cycles of the autonomous rotor-bearing system (no unbalance; gravity and static
// loads kept) at constant speeds, by shooting on RotorCycleFlow (rotor_cycle_flow.h), with
// their Floquet multipliers, and the Hopf branches from the linear onsets
// (docs/numerics.md, "Periodic orbits by shooting"):
// - at each requested speed a cycle from the previous speed's cycle, else from a short settle
//   from rest; below the lowest speed with a stable cycle the branch is continued downwards (the
//   whirl that persists below a subcritical onset);
// - from each linear onset the branch is followed in amplitude (the speed solved for), from
//   the critical eigenvector scaled small: its direction gives the Hopf type, its turning
//   point the fold of a subcritical branch.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/model.h"
#include "stability/campbell.h"
#include "stability/periodic_orbit.h"
#include "stability/poincare_returns.h"
#include "transient/rotor_cycle_flow.h"

namespace whirl {

enum class CycleStatus { kConverged, kNone, kFailed, kQuasiPeriodic };
const char* to_string(CycleStatus s);  // "converged" | "none" | "failed" | "quasi-periodic"

struct FilmEccentricity {
  std::string film;  // the bearing's name; "NAME.inner" / "NAME.outer" for a floating ring
  double value = 0.0;
};

struct WhirlCycle {
  double speed_hz = 0.0;
  CycleStatus status = CycleStatus::kFailed;
  std::string message;  // why not converged; the evidence of a quasi-periodic motion
  double period_s = 0.0;
  double whirl_frequency_hz = 0.0;
  std::vector<FilmEccentricity> max_eps;  // largest eccentricity ratio over the cycle
  FloquetMultipliers floquet;
  double flow_direction_error = 0.0;  // of the monodromy (PeriodicOrbit::flow_direction_error)
  bool stable = false;
  int newton_iterations = 0;
  // Quasi-periodic: the motion's two strongest incommensurate frequencies (Hz), from the
  // settle's tail, the strongest first.
  std::vector<double> frequencies_hz;
  Eigen::VectorXd x0;  // a point of the cycle (RotorCycleFlow's state), for continuation
  int phase_component = -1;  // the component of x0 held by the phase condition
};

struct HopfPoint {
  double speed_hz = 0.0;      // the linear onset (Campbell crossing)
  double frequency_hz = 0.0;  // of the critical mode there
  std::string type;           // "subcritical" | "supercritical" | "undetermined"
  std::optional<double> fold_speed_hz;  // a subcritical branch's turning point, if reached
  // The speed where the branch starts, extrapolated from its two smallest orbits
  // (s = s0 + k A^2): agrees with speed_hz when the branch really emanates there.
  std::optional<double> branch_speed_hz;
  std::vector<WhirlCycle> branch;  // by increasing amplitude
  std::string message;             // why the branch ended
};

struct CycleProgress {
  // "cycle" | "branch" | "settle" (done of total chunks) | "shooting" (integration done of
  // total in Newton iteration `iteration`)
  std::string stage;
  double speed_hz = 0.0;
  int done = 0, total = 0;
  int iteration = 0;
};

struct CycleOptions {
  RotorFlowOptions flow;
  ShootingOptions shooting = default_shooting();
  // The settle from rest before the first shooting: at least this many shaft revolutions
  // and settle_whirl_periods periods of the slowest unstable mode of the equilibrium (a ring
  // whirl near 0.1 x the shaft speed needs ten times the shaft's revolutions).
  double settle_revolutions = 150.0;
  double settle_whirl_periods = 50.0;
  // Periods of the settle's tail from which the period and the start point are read.
  double window_revolutions = 30.0;
  int samples_per_revolution = 40;
  int samples_per_period = 200;  // for max eps over a converged cycle
  // A cycle whose position range is below this fraction of the clearance is the
  // equilibrium (status none).
  double min_amplitude = 1e-3;
  // The shooting's monodromy by differences takes n + 1 integrations of a period per Newton
  // iteration (n the state's dimension): above this n it is not attempted, and the settle's
  // tail alone tells quasi-periodic from failed (the turbocharger's n = 112 took over 25 min).
  int max_shooting_dimension = 40;
  // When the shooting cannot close the settled motion: the test of its Poincaré returns over
  // the settle's tail (window_revolutions) that reports it quasi-periodic.
  QuasiPeriodicCriteria quasi_periodic;
  // Hopf branches: the amplitudes (fractions of the clearance) of the first orbits and the
  // growth factor of the steps, up to branch_points orbits or max eps above branch_max_eps.
  double branch_first_amplitude = 0.03;
  double branch_growth = 1.4;
  int branch_points = 14;
  double branch_max_eps = 0.97;
  // Rounds of halving the amplitude steps on either side of a subcritical branch's turning
  // point before its fold is read: each round two more orbits (docs/numerics.md, "Periodic
  // orbits by shooting", fold refinement).
  int fold_refinements = 3;
  std::function<void(const CycleProgress&)> progress;
  // Checked between speeds, branch orbits and (by analyse_cycles, through shooting.stop)
  // the shooting's integrations: the cycles converged so far are kept.
  const std::atomic<bool>* stop = nullptr;
  static ShootingOptions default_shooting();
};

struct CyclesResult {
  std::vector<WhirlCycle> cycles;  // one per requested speed
  std::vector<HopfPoint> hopf;     // one per linear onset (crossing to unstable) in range
  CampbellResult campbell;         // the equilibrium's linear analysis over the speeds
  // The equilibrium's eccentricity ratio of each film at campbell.speeds_hz (empty where
  // its analysis failed): where the bifurcation diagram draws its stable/unstable bar.
  std::vector<std::vector<FilmEccentricity>> equilibrium_eps;
  bool interrupted = false;
};

// The model without unbalance (the system whose cycles these are).
Model autonomous_model(CaseSpec spec);

// The cycle at the flow's speed: from `start` (a cycle at a nearby speed) if given, else (or
// when that fails, and `settle`) from a settle from rest; whirl_hz, the slowest unstable
// mode's frequency of the equilibrium (0: unknown), sets the settle's length. Failures are a
// status.
WhirlCycle find_cycle(RotorCycleFlow& flow, const std::optional<WhirlCycle>& start, bool settle,
                      const CycleOptions& options, double whirl_hz = 0.0);

// A converged shooting as a cycle at the flow's speed: multipliers, max eps, and status none
// when it is the equilibrium (where x(T) = x(0) for any T). Throws FlowError.
WhirlCycle cycle_from_orbit(RotorCycleFlow& flow, const PeriodicOrbit& orbit, int phase_component,
                            const CycleOptions& options);

// The branch from a linear onset (a crossing to unstable).
HopfPoint follow_hopf_branch(const Model& model, const Crossing& onset, const CycleOptions& options);

// Everything over increasing speeds: the equilibrium's Campbell sweep (campbell_options'
// speeds), the Hopf branches of its onsets, the cycles at its speeds. The model must have
// no unbalance (autonomous_model).
CyclesResult analyse_cycles(const Model& model, const CampbellOptions& campbell_options, const CycleOptions& options);

}  // namespace whirl
