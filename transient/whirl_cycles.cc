// Whirl limit cycles, their stability and the Hopf branches; see whirl_cycles.h.
#include "transient/whirl_cycles.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "stability/linearize.h"
#include "stability/operating_point.h"
#include "stability/poincare_returns.h"
#include "stability/spectral_peaks.h"

namespace whirl {
namespace {

// The Poincaré section of a settled trajectory: maxima of the position of the massed DOF
// whose position swings most.
struct SectionReturns : PoincareReturns {
  int dof = -1;
  double range = 0.0;  // max - min of the DOF's position over the window, m
};

SectionReturns section_returns(const RotorCycleFlow& flow, const Model& model, const std::vector<ModelState>& states,
                               double dt) {
  SectionReturns best;
  for (int dof = 0; dof < model.num_positions; ++dof) {
    if (flow.velocity_component(dof) < 0 || flow.position_component(dof) < 0) continue;
    std::vector<double> q, v;
    for (const ModelState& s : states) q.push_back(s.q(dof)), v.push_back(s.v(dof));
    const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
    if (q.empty() || *hi - *lo <= best.range) continue;
    best.PoincareReturns::operator=(poincare_returns(q, v, dt));
    best.dof = dof;
    best.range = *hi - *lo;
  }
  return best;
}

std::vector<FilmEccentricity> max_eccentricities(const Model& model, const std::vector<ModelState>& states) {
  std::vector<FilmEccentricity> out;
  for (const BearingPlacement& p : model.bearings) {
    const std::vector<double> c = p.bearing->clearances();
    if (c.empty()) continue;
    const std::string name = p.bearing->name();
    const bool ring = p.bearing->has_ring();
    double inner = 0.0, outer = 0.0;
    for (const ModelState& s : states) {
      const BearingInput in = bearing_input(p, s);
      const Eigen::Vector2d journal = in.position.head<2>();
      if (!ring) {
        inner = std::max(inner, journal.norm() / c[0]);
        continue;
      }
      const Eigen::Vector2d ring_pos = in.position.segment<2>(2);
      inner = std::max(inner, (journal - ring_pos).norm() / c[0]);
      outer = std::max(outer, ring_pos.norm() / c[1]);
    }
    if (ring) {
      out.push_back({name + ".inner", inner});
      out.push_back({name + ".outer", outer});
    } else {
      out.push_back({name, inner});
    }
  }
  return out;
}

// The position range of the orbit over its massed DOFs, as a fraction of the clearance.
double orbit_amplitude(const RotorCycleFlow& flow, const Model& model, const std::vector<ModelState>& states) {
  double largest = 0.0;
  for (int dof = 0; dof < model.num_positions; ++dof) {
    if (flow.position_component(dof) < 0) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const ModelState& s : states) lo = std::min(lo, s.q(dof)), hi = std::max(hi, s.q(dof));
    largest = std::max(largest, hi - lo);
  }
  return largest / flow.clearance();
}

}  // namespace

WhirlCycle cycle_from_orbit(RotorCycleFlow& flow, const PeriodicOrbit& orbit, int phase_component,
                            const CycleOptions& options) {
  const Model& model = flow.model();
  WhirlCycle c;
  c.speed_hz = flow.parameter();
  c.phase_component = phase_component;
  c.newton_iterations = orbit.iterations;
  c.x0 = orbit.x0;
  c.period_s = orbit.period;
  c.whirl_frequency_hz = 1.0 / orbit.period;
  const std::vector<ModelState> states = flow.trajectory(orbit.x0, orbit.period, options.samples_per_period);
  if (orbit_amplitude(flow, model, states) < options.min_amplitude) {
    c.status = CycleStatus::kNone;
    c.message = "the shooting converged onto the equilibrium";
    return c;
  }
  c.status = CycleStatus::kConverged;
  c.max_eps = max_eccentricities(model, states);
  c.floquet = floquet_multipliers(orbit.monodromy, orbit.period);
  c.flow_direction_error = orbit.flow_direction_error;
  c.stable = c.floquet.stable;
  return c;
}

namespace {

ShootingSpec phase_condition(int velocity_component) { return {{{velocity_component, 0.0}}, false}; }

// The quasi-periodic test of the settle's tail and the motion's two strongest frequencies.
struct TailEvidence {
  ReturnsVerdict verdict;
  MotionFrequencies frequencies;
  std::string text() const {
    std::string t = verdict.evidence;
    if (frequencies.strongest_hz > 0.0)
      t += fmt::format("; frequencies {:.5g} Hz", frequencies.strongest_hz);
    if (frequencies.second_hz > 0.0)
      t += fmt::format(" and {:.5g} Hz (ratio {:.4g}, resolution {:.2g} Hz)", frequencies.second_hz,
                       frequencies.second_hz / frequencies.strongest_hz, frequencies.resolution_hz);
    return t;
  }
};

std::vector<double> positions_of(const std::vector<ModelState>& states, int dof) {
  std::vector<double> q;
  for (const ModelState& s : states) q.push_back(s.q(dof));
  return q;
}

// The motion's frequencies over at least kRecordPeriods periods of its strongest one in the
// record (a record of a few periods cannot resolve two whirls), continued from its end at
// the record's spacing when shorter.
MotionFrequencies resolved_frequencies(RotorCycleFlow& flow, const std::vector<ModelState>& record, int dof,
                                       double dt) {
  constexpr double kRecordPeriods = 20.0;
  const MotionFrequencies f = motion_frequencies(positions_of(record, dof), dt);
  const double needed = kRecordPeriods / std::max(f.strongest_hz, f.resolution_hz);
  if (!(f.strongest_hz > 0.0) || record.size() * dt >= needed) return f;
  const int samples = static_cast<int>(std::ceil(needed / dt));
  return motion_frequencies(positions_of(flow.trajectory(flow.reduce(record.back()), samples * dt, samples, true), dof), dt);
}

// The quasi-periodic test on the settle's tail; when it holds too few returns (a whirl
// much slower than the shaft), on a longer continuation from its end over that many periods.
// The frequencies only where the returns say quasi-periodic (their evidence).
TailEvidence tail_evidence(RotorCycleFlow& flow, const Model& model, const std::vector<ModelState>& tail,
                           const SectionReturns& r, double dt, double period, const CycleOptions& options) {
  const QuasiPeriodicCriteria& criteria = options.quasi_periodic;
  TailEvidence e;
  if (static_cast<int>(r.positions.size()) >= criteria.min_returns) {
    e.verdict = classify_returns(r.positions, r.range, criteria);
    if (e.verdict.quasi_periodic) e.frequencies = resolved_frequencies(flow, tail, r.dof, dt);
    return e;
  }
  constexpr double kMargin = 1.5;  // on the period estimated from the tail's few returns
  constexpr int kSamplesPerWhirl = 50;
  const int periods = static_cast<int>(std::ceil(kMargin * (criteria.min_returns + 1)));
  const std::vector<ModelState> longer = flow.trajectory(flow.reduce(tail.back()), periods * period,
                                                         periods * kSamplesPerWhirl, true);
  const SectionReturns more = section_returns(flow, model, longer, period / kSamplesPerWhirl);
  e.verdict = classify_returns(more.positions, more.range, criteria);
  if (e.verdict.quasi_periodic) e.frequencies = resolved_frequencies(flow, longer, more.dof, period / kSamplesPerWhirl);
  return e;
}

// A motion that the shooting did not (or could not) close: quasi-periodic when the settle's
// tail says so, else failed; the message gives why and the evidence.
WhirlCycle unclosed_motion(WhirlCycle c, const TailEvidence& e, const std::string& why) {
  c.status = e.verdict.quasi_periodic ? CycleStatus::kQuasiPeriodic : CycleStatus::kFailed;
  c.message = fmt::format("{}; after the settle: {}{}", why, e.text(),
                          e.verdict.quasi_periodic ? " (no return to a fixed point: quasi-periodic)" : "");
  if (e.verdict.quasi_periodic && e.frequencies.second_hz > 0.0)
    c.frequencies_hz = {e.frequencies.strongest_hz, e.frequencies.second_hz};
  return c;
}

// The settle from rest (CycleOptions::settle_revolutions, settle_whirl_periods) in chunks,
// with progress and a stop check between them; nullopt when stopped.
std::optional<ModelState> settle_from_rest(RotorCycleFlow& flow, const Model& model, double whirl_hz,
                                           const CycleOptions& options) {
  constexpr int kChunks = 10;
  const double speed = flow.parameter();
  double duration = options.settle_revolutions / speed;
  if (whirl_hz > 0.0) duration = std::max(duration, options.settle_whirl_periods / whirl_hz);
  ModelState s = model.rest_state();
  s.shaft_speed = speed * 2.0 * std::numbers::pi;
  for (int k = 0; k < kChunks; ++k) {
    if (options.progress) options.progress({"settle", speed, k, kChunks});
    if (options.shooting.stop && options.shooting.stop->load()) return std::nullopt;
    s = flow.trajectory(flow.reduce(s), duration / kChunks, 1, true).back();
  }
  return s;
}

// The shooting's options with progress reported as the cycles' "shooting" stage.
ShootingOptions reporting_shooting(const CycleOptions& options, double speed_hz) {
  ShootingOptions o = options.shooting;
  if (options.progress)
    o.progress = [progress = options.progress, speed_hz](int iteration, int done, int total) {
      progress({"shooting", speed_hz, done, total, iteration});
    };
  return o;
}

// The cycle from a settle from rest: period and start point from the settle's tail.
WhirlCycle cycle_from_settle(RotorCycleFlow& flow, const Model& model, double whirl_hz, const CycleOptions& options) {
  WhirlCycle c;
  c.speed_hz = flow.parameter();
  const double window = options.window_revolutions / c.speed_hz;
  const std::optional<ModelState> settled = settle_from_rest(flow, model, whirl_hz, options);
  if (!settled) {
    c.message = "interrupted in the settle";
    return c;  // status failed
  }
  const int samples = static_cast<int>(options.window_revolutions * options.samples_per_revolution);
  const std::vector<ModelState> tail = flow.trajectory(flow.reduce(*settled), window, samples, true);
  const SectionReturns r = section_returns(flow, model, tail, window / samples);
  if (r.dof < 0 || r.range < options.min_amplitude * flow.clearance() || r.times.size() < 3) {
    c.status = CycleStatus::kNone;
    c.message = fmt::format("the settle from rest decays to the equilibrium (position range {:.3g} of the clearance)",
                            r.range / flow.clearance());
    return c;
  }
  const std::size_t n = r.times.size();
  const double period = (r.times[n - 1] - r.times[n - 3]) / 2.0;
  if (flow.dimension() > options.max_shooting_dimension)
    return unclosed_motion(c, tail_evidence(flow, model, tail, r, window / samples, period, options),
                           fmt::format("the shooting was not attempted: the state has {} components (above {}; "
                                       "{} integrations of a period per Newton iteration)",
                                       flow.dimension(), options.max_shooting_dimension, flow.dimension() + 1));
  Eigen::VectorXd x0 = flow.reduce(tail[r.last_sample]);
  const int phase = flow.velocity_component(r.dof);
  const PeriodicOrbit orbit =
      shoot_periodic_orbit(flow, x0, period, phase_condition(phase), reporting_shooting(options, c.speed_hz));
  if (orbit.status == ShootingStatus::kConverged) return cycle_from_orbit(flow, orbit, phase, options);
  if (orbit.status == ShootingStatus::kEquilibrium || orbit.status == ShootingStatus::kInterrupted) {
    c.status = orbit.status == ShootingStatus::kEquilibrium ? CycleStatus::kNone : CycleStatus::kFailed;
    c.message = "the shooting from the settle " + orbit.message;
    return c;
  }
  return unclosed_motion(c, tail_evidence(flow, model, tail, r, window / samples, period, options), orbit.message);
}

}  // namespace

const char* to_string(CycleStatus s) {
  switch (s) {
    case CycleStatus::kConverged: return "converged";
    case CycleStatus::kNone: return "none";
    case CycleStatus::kFailed: return "failed";
    case CycleStatus::kQuasiPeriodic: return "quasi-periodic";
  }
  return "?";
}

ShootingOptions CycleOptions::default_shooting() {
  ShootingOptions o;
  o.tolerance = 1e-6;       // of the clearance: 100 x IDA's relative accuracy
  o.difference_step = 3e-5;  // about sqrt(rtol) of RotorFlowOptions
  // Central differences for the multipliers where the forward ones fail the flow-direction
  // check (floating rings: docs/numerics.md, "Floating-ring cycles").
  o.floquet_step = 1e-3;
  o.max_iterations = 12;
  // Journals near eps = 1 leave a few hundredths of the clearance to the wall: long steps
  // close the film, and are halved until they do not.
  o.max_step = 0.05;
  o.step_halvings = 8;
  return o;
}

Model autonomous_model(CaseSpec spec) {
  spec.rotor.unbalance.clear();
  return build_model(spec);
}

WhirlCycle find_cycle(RotorCycleFlow& flow, const std::optional<WhirlCycle>& start, bool settle,
                      const CycleOptions& options, double whirl_hz) {
  WhirlCycle c;
  c.speed_hz = flow.parameter();
  c.status = CycleStatus::kNone;
  if (start && start->status == CycleStatus::kConverged) {
    try {
      const PeriodicOrbit orbit = shoot_periodic_orbit(flow, start->x0, start->period_s, phase_condition(start->phase_component),
                                                       reporting_shooting(options, c.speed_hz));
      if (orbit.status == ShootingStatus::kConverged) c = cycle_from_orbit(flow, orbit, start->phase_component, options);
      else c.message = fmt::format("from the cycle at {:.6g} Hz: {}", start->speed_hz, orbit.message);
      if (orbit.status == ShootingStatus::kInterrupted) c.status = CycleStatus::kFailed;
    } catch (const FlowError& e) {
      c.message = fmt::format("from the cycle at {:.6g} Hz: {}", start->speed_hz, e.what());
    }
    if (c.status != CycleStatus::kNone || !settle) return c;
  }
  if (!settle) {
    c.message = "no cycle to start from";
    return c;
  }
  try {
    return cycle_from_settle(flow, flow.model(), whirl_hz, options);
  } catch (const FlowError& e) {
    c.status = CycleStatus::kFailed;
    c.message = e.what();
    return c;
  }
}

namespace {

CampbellResult equilibrium_campbell(const Model& model, const CampbellOptions& options) {
  OperatingPointOptions op;
  op.linearize.penalty_stiffness = model.spec.campbell.penalty_stiffness;
  const LinearizerFactory factory = [&model, op] {
    auto linearizer = std::make_shared<EquilibriumLinearizer>(model, op);
    return Linearizer([linearizer](double speed_hz) { return (*linearizer)(speed_hz); });
  };
  return run_campbell(factory, options);
}

// Warm-started from speed to speed as the sweep's were; a speed whose linear analysis failed
// is skipped, and one whose equilibrium fails here (it solved in the sweep) is left empty.
std::vector<std::vector<FilmEccentricity>> equilibrium_eccentricities(const Model& model, const CampbellResult& campbell) {
  OperatingPointOptions op;
  op.linearize.penalty_stiffness = model.spec.campbell.penalty_stiffness;
  EquilibriumLinearizer equilibria(model, op);
  std::vector<std::vector<FilmEccentricity>> out(campbell.speeds_hz.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!campbell.status[k].ok) continue;
    try {
      out[k] = max_eccentricities(model, {equilibria.equilibrium(campbell.speeds_hz[k])});
    } catch (const std::runtime_error&) {  // EquilibriumError or a film's: no bar there
    }
  }
  return out;
}

bool stop_requested(const CycleOptions& options) { return options.stop && options.stop->load(); }

// The slowest whirl among the equilibrium's unstable modes at sweep speed k, Hz (0: none).
double slowest_unstable_hz(const CampbellResult& campbell, std::size_t k) {
  double slowest = 0.0;
  if (!campbell.status[k].ok) return slowest;
  for (const Mode& m : campbell.modal[k].modes)
    if (m.growing && m.frequency_hz > 0.0 && (slowest == 0.0 || m.frequency_hz < slowest))
      slowest = m.frequency_hz;
  return slowest;
}

// Upwards: from the previous speed's cycle, else from a settle where the equilibrium is
// unstable. Then downwards from the lowest speed with a stable cycle, from cycle to cycle:
// below a subcritical onset that is the large whirl, not the small unstable cycle beside it.
void sweep_speeds(const Model& model, const CampbellResult& campbell, const CycleOptions& options, CyclesResult& r) {
  const std::vector<double>& speeds = campbell.speeds_hz;
  RotorCycleFlow flow(model, speeds.front(), options.flow);
  std::optional<WhirlCycle> previous;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (stop_requested(options)) return void(r.interrupted = true);
    if (options.progress) options.progress({"cycle", speeds[k], static_cast<int>(k), static_cast<int>(speeds.size())});
    flow.set_parameter(speeds[k]);
    const bool equilibrium_stable = campbell.status[k].ok && campbell.modal[k].stable();
    WhirlCycle c = find_cycle(flow, previous, !equilibrium_stable, options, slowest_unstable_hz(campbell, k));
    if (stop_requested(options) && c.status != CycleStatus::kConverged) return void(r.interrupted = true);
    if (c.status == CycleStatus::kNone && equilibrium_stable && !previous)
      c.message = "the equilibrium is stable and no cycle continues from a lower speed";
    previous = c.status == CycleStatus::kConverged ? std::optional<WhirlCycle>(c) : std::nullopt;
    r.cycles.push_back(std::move(c));
  }
  const auto first = std::find_if(r.cycles.begin(), r.cycles.end(),
                                  [](const WhirlCycle& c) { return c.status == CycleStatus::kConverged && c.stable; });
  for (auto k = first - r.cycles.begin() - 1; first != r.cycles.end() && k >= 0; --k) {
    if (stop_requested(options)) return void(r.interrupted = true);
    flow.set_parameter(speeds[k]);
    WhirlCycle c = find_cycle(flow, r.cycles[k + 1], false, options);
    if (c.status != CycleStatus::kConverged) {
      r.cycles[k].message += (r.cycles[k].message.empty() ? "" : "; ") + std::string("downwards ") + c.message;
      break;
    }
    r.cycles[k] = std::move(c);
  }
}

}  // namespace

CyclesResult analyse_cycles(const Model& model, const CampbellOptions& campbell_options, const CycleOptions& options) {
  if (!model.rotor.unbalance.empty())
    throw std::invalid_argument("cycles: the model must have no unbalance (autonomous_model)");
  CyclesResult r;
  r.campbell = equilibrium_campbell(model, campbell_options);
  r.equilibrium_eps = equilibrium_eccentricities(model, r.campbell);
  CycleOptions stoppable = options;  // a stop also ends a shooting between its integrations
  if (!stoppable.shooting.stop) stoppable.shooting.stop = options.stop;
  for (const Crossing& c : r.campbell.crossings) {
    if (c.to != CrossingDirection::kToUnstable || stop_requested(options)) continue;
    try {
      r.hopf.push_back(follow_hopf_branch(model, c, stoppable));
    } catch (const std::exception& e) {  // the onset's equilibrium or modes, or a film
      HopfPoint h;
      h.speed_hz = c.speed_hz;
      h.frequency_hz = c.frequency_hz;
      h.type = "undetermined";
      h.message = fmt::format("no branch from the onset at {:.6g} Hz: {}", c.speed_hz, e.what());
      r.hopf.push_back(std::move(h));
    }
  }
  sweep_speeds(model, r.campbell, stoppable, r);
  r.interrupted = r.interrupted || stop_requested(options);
  return r;
}

}  // namespace whirl
