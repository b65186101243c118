// The Hopf branches from the linear onsets and the sweep over the requested speeds; see
// whirl_cycles.h.
#include <algorithm>
#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "stability/linearize.h"
#include "stability/operating_point.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

// Ctrl-C, through the cycles' flag or the shooting's own (an API caller may set either).
bool stopped(const CycleOptions& options) {
  return (options.stop && options.stop->load()) || (options.shooting.stop && options.shooting.stop->load());
}

// The critical mode at the onset: the eigenvector whose frequency is nearest the crossing's.
struct CriticalMode {
  ModelState equilibrium;
  Eigen::VectorXcd shape;  // over the LinearSystem's DOFs (positions, then ring angles)
  double omega = 0.0;      // rad/s
};

CriticalMode critical_mode(const Model& model, const Crossing& onset) {
  ModelWorkspace ws = model.make_workspace();
  CriticalMode m;
  m.equilibrium = equilibrium_state(model, onset.speed_hz, ws);
  const LinearSystem system = linearize(model, m.equilibrium, ws, {model.spec.campbell.penalty_stiffness});
  ModalOptions modal;
  modal.modes = model.spec.campbell.modes;
  const ModalResult modes = solve_modes(system, modal);
  if (modes.modes.empty()) throw std::runtime_error(fmt::format("no modes at the onset {:.6g} Hz", onset.speed_hz));
  const auto nearest = std::min_element(modes.modes.begin(), modes.modes.end(), [&](const Mode& a, const Mode& b) {
    return std::abs(a.frequency_hz - onset.frequency_hz) < std::abs(b.frequency_hz - onset.frequency_hz);
  });
  m.shape = nearest->shape;
  m.omega = 2.0 * std::numbers::pi * nearest->frequency_hz;
  return m;
}

// The equilibrium plus amplitude A (m at `dof`) of the mode at the phase where that DOF's
// velocity is zero and its position largest.
ModelState mode_state(const Model& model, const CriticalMode& m, int dof, double amplitude) {
  const std::complex<double> i(0.0, 1.0);
  const Eigen::VectorXcd z = m.shape / m.shape(dof) * amplitude;
  ModelState s = m.equilibrium;
  for (int k = 0; k < model.num_positions; ++k) {
    s.q(k) += z(k).real();
    s.v(k) = (i * m.omega * z(k)).real();
  }
  for (int r = 0; r < model.num_rings; ++r) s.ring_speed(r) += (i * m.omega * z(model.num_positions + r)).real();
  return s;
}

// The massed DOF with the largest modal amplitude: its position maximum is the branch's
// amplitude coordinate, its velocity the phase condition.
int amplitude_dof(const RotorCycleFlow& flow, const Model& model, const CriticalMode& m) {
  int best = -1;
  for (int dof = 0; dof < model.num_positions; ++dof)
    if (flow.velocity_component(dof) >= 0 && flow.position_component(dof) >= 0 &&
        (best < 0 || std::abs(m.shape(dof)) > std::abs(m.shape(best))))
      best = dof;
  return best;
}

// Type and branch start from the orbits' speeds against their amplitudes (s = s0 + k A^2
// through the two smallest).
void classify(HopfPoint& h, const std::vector<double>& amplitudes) {
  const std::vector<WhirlCycle>& b = h.branch;
  if (b.size() < 2) {
    h.message += (h.message.empty() ? "" : "; ") + std::string("fewer than two orbits on the branch");
    return;
  }
  const double a1 = amplitudes[0] * amplitudes[0], a2 = amplitudes[1] * amplitudes[1];
  const double k = (b[1].speed_hz - b[0].speed_hz) / (a2 - a1);
  h.branch_speed_hz = b[0].speed_hz - k * a1;
  h.type = k > 0.0 ? "supercritical" : "subcritical";
}

// The first interior orbit where the branch's speed stops falling and rises again: the
// subcritical branch's turning point (none: -1).
int turning_orbit(const std::vector<WhirlCycle>& b) {
  for (std::size_t j = 1; j + 1 < b.size(); ++j)
    if (b[j].speed_hz <= b[j - 1].speed_hz && b[j].speed_hz < b[j + 1].speed_hz) return static_cast<int>(j);
  return -1;
}

// The fold: the vertex of the parabola s(A) through the three orbits around the turn.
std::optional<double> fold_speed(const std::vector<WhirlCycle>& b, const std::vector<double>& amplitudes) {
  const int j = turning_orbit(b);
  if (j < 0) return std::nullopt;
  const double x0 = amplitudes[j - 1], x1 = amplitudes[j], x2 = amplitudes[j + 1];
  const double y0 = b[j - 1].speed_hz, y1 = b[j].speed_hz, y2 = b[j + 1].speed_hz;
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1), c2 = (d12 - d01) / (x2 - x0);
  const double c1 = d01 - c2 * (x0 + x1), xv = -c1 / (2.0 * c2);
  return y0 + (xv - x0) * (d01 + c2 * (xv - x1));
}

// The start of the orbit at `amplitude`: the secant through the last two orbits, else the
// linear mode (corrected as the first orbit corrected it); parameter 0: the onset.
struct BranchGuess {
  Eigen::VectorXd x0;
  double period = 0.0, parameter = 0.0;
};

BranchGuess branch_guess(const RotorCycleFlow& flow, const Model& model, const CriticalMode& mode, int dof,
                         double amplitude, const std::vector<double>& amplitudes, const std::vector<WhirlCycle>& branch) {
  BranchGuess g{flow.reduce(mode_state(model, mode, dof, amplitude)), 2.0 * std::numbers::pi / mode.omega, 0.0};
  const std::size_t n = branch.size();
  if (n >= 2) {
    const double t = (amplitude - amplitudes[n - 1]) / (amplitudes[n - 1] - amplitudes[n - 2]);
    const WhirlCycle &p = branch[n - 1], &q = branch[n - 2];
    g = {p.x0 + t * (p.x0 - q.x0), p.period_s + t * (p.period_s - q.period_s), p.speed_hz + t * (p.speed_hz - q.speed_hz)};
  } else if (n == 1) {
    g.x0 += branch[0].x0 - flow.reduce(mode_state(model, mode, dof, amplitudes[0]));
    g.period = branch[0].period_s;
    g.parameter = branch[0].speed_hz;
  }
  return g;
}

// One orbit of the branch at `amplitude` (m at the amplitude DOF, above its equilibrium)
// from guess g: converged, or why not (an interrupted shooting is failed, too).
struct BranchSetting {
  RotorCycleFlow& flow;
  const CriticalMode& mode;
  int dof, phase, position;
};

WhirlCycle branch_orbit(const BranchSetting& b, double amplitude, const BranchGuess& g, const CycleOptions& options) {
  WhirlCycle c;
  try {
    b.flow.set_parameter(g.parameter);
    const ShootingSpec spec{{{b.phase, 0.0}, {b.position, b.mode.equilibrium.q(b.dof) + amplitude}}, true};
    const PeriodicOrbit orbit = shoot_periodic_orbit(b.flow, g.x0, g.period, spec, options.shooting);
    if (orbit.status == ShootingStatus::kConverged) {
      b.flow.set_parameter(orbit.parameter);
      return cycle_from_orbit(b.flow, orbit, b.phase, options);
    }
    c.message = orbit.message;
  } catch (const FlowError& e) {
    c.message = e.what();
  }
  return c;
}

double largest_eps(const WhirlCycle& c) {
  double eps = 0.0;
  for (const FilmEccentricity& e : c.max_eps) eps = std::max(eps, e.value);
  return eps;
}

// Orbits halfway (in amplitude) on either side of the turning point, `rounds` times, each from
// its nearer neighbour: the parabola through the three around the turn then spans a quarter
// of the amplitude step per round fewer, and its vertex (the fold) is that much closer.
void refine_turn(const BranchSetting& b, HopfPoint& h, std::vector<double>& amplitudes, const CycleOptions& options) {
  for (int round = 0; round < options.fold_refinements; ++round) {
    const int j = turning_orbit(h.branch);
    if (j < 0) return;
    for (const int side : {j + 1, j}) {  // the upper half first: its index is unchanged by the other
      const double amplitude = 0.5 * (amplitudes[side - 1] + amplitudes[side]);
      const WhirlCycle& near = h.branch[side];
      if (options.progress)
        options.progress({"branch", near.speed_hz, static_cast<int>(h.branch.size()),
                          options.branch_points + 2 * options.fold_refinements});
      WhirlCycle c = branch_orbit(b, amplitude, {near.x0, near.period_s, near.speed_hz}, options);
      if (c.status != CycleStatus::kConverged) return;  // the coarser fold stands
      h.branch.insert(h.branch.begin() + side, std::move(c));
      amplitudes.insert(amplitudes.begin() + side, amplitude);
    }
  }
}

}  // namespace

HopfPoint follow_hopf_branch(const Model& model, const Crossing& onset, const CycleOptions& options) {
  HopfPoint h;
  h.speed_hz = onset.speed_hz;
  h.frequency_hz = onset.frequency_hz;
  h.type = "undetermined";
  const CriticalMode mode = critical_mode(model, onset);
  RotorCycleFlow flow(model, onset.speed_hz, options.flow);
  const int dof = amplitude_dof(flow, model, mode);
  if (dof < 0) {
    h.message = "no DOF with mass to hold the phase condition";
    return h;
  }
  const BranchSetting setting{flow, mode, dof, flow.velocity_component(dof), flow.position_component(dof)};
  std::vector<double> amplitudes;
  double growth = options.branch_growth;
  for (int j = 0; j < options.branch_points && !stopped(options);) {
    if (options.progress) options.progress({"branch", flow.parameter(), j, options.branch_points});
    const double amplitude = amplitudes.empty() ? options.branch_first_amplitude * flow.clearance() : amplitudes.back() * growth;
    BranchGuess g = branch_guess(flow, model, mode, dof, amplitude, amplitudes, h.branch);
    g.parameter = g.parameter > 0.0 ? g.parameter : onset.speed_hz;
    WhirlCycle c = branch_orbit(setting, amplitude, g, options);
    if (c.status == CycleStatus::kConverged) {
      h.branch.push_back(std::move(c));
      amplitudes.push_back(amplitude);
      ++j;
      if (largest_eps(h.branch.back()) > options.branch_max_eps) break;
      continue;
    }
    if (stopped(options)) {
      h.message = "the branch was interrupted";
      break;
    }
    // A failed orbit: a shorter amplitude step, twice; then the branch ends there.
    if (amplitudes.empty() || growth < std::pow(options.branch_growth, 0.25)) {
      h.message = fmt::format("the branch ends at amplitude {:.3g} of the clearance: {}", amplitude / flow.clearance(), c.message);
      break;
    }
    growth = std::sqrt(growth);
  }
  classify(h, amplitudes);
  if (h.type == "subcritical" && !stopped(options)) {
    refine_turn(setting, h, amplitudes, options);
    h.fold_speed_hz = fold_speed(h.branch, amplitudes);
  }
  return h;
}

}  // namespace whirl
