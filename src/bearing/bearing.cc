// The bearing factory, the finite-difference default of Bearing::coefficients() and its
// film step rule.
#include "bearing/bearing.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "bearing/floating_ring_bearing.h"
#include "bearing/journal_bearing.h"
#include "bearing/linear_bearing.h"
#include "film/film_model.h"

namespace whirl {
namespace {

// Local outputs as one vector: forces on the positions, then the ring torque.
Eigen::VectorXd outputs(const BearingOutput& out, int n_pos, bool ring) {
  Eigen::VectorXd y(n_pos + (ring ? 1 : 0));
  y.head(n_pos) = out.force.head(n_pos);
  if (ring) y(n_pos) = out.ring_torque;
  return y;
}

std::unique_ptr<FilmModel> film_of(const BearingSpec& spec, const FilmSpec& film,
                                   const char* which) {
  try {
    return make_film_model(film);
  } catch (const std::invalid_argument& e) {
    // The film's messages start "film: "; the bearing's prefix names the film already.
    std::string_view what = e.what();
    if (what.starts_with("film: ")) what.remove_prefix(6);
    throw std::invalid_argument(fmt::format("bearing '{}', {}: {}", spec.name, which, what));
  }
}

}  // namespace

BearingOutput Bearing::resolution(const BearingInput& in, BearingWorkspace& ws) const {
  const BearingOutput warm = evaluate(in, ws);
  const std::unique_ptr<BearingWorkspace> fresh_ws = make_workspace();
  const BearingOutput fresh = evaluate(in, *fresh_ws);
  BearingOutput out = tolerance_loads(warm);
  out.force = out.force.cwiseMax(2.0 * (fresh.force - warm.force).cwiseAbs());
  out.ring_torque = std::max(out.ring_torque, 2.0 * std::abs(fresh.ring_torque - warm.ring_torque));
  return out;
}

BearingCoefficients Bearing::coefficients(const BearingInput& in, BearingWorkspace& ws,
                                          Differences differences) const {
  const int n = num_positions();
  const bool ring = has_ring();
  const std::vector<double> c = clearances();
  if (c.empty()) {
    throw std::logic_error("bearing '" + name() +
                           "' has no film clearance to scale finite differences with");
  }
  // Central differences: truncation ~ (h/c)^2 = 1e-8 of the force's scale, roundoff
  // ~ eps / 1e-4 ~ 1e-12 (closed forms) or the film solver's tolerance / 1e-4; both far
  // below the accuracy that eigenvalues need, also at eccentricity ratios up to ~0.9.
  const double c_min = *std::min_element(c.begin(), c.end());
  const double h = film_position_step(c_min);
  const double hv = film_velocity_step(c_min, in.shaft_speed);
  // Film loads are linear in the surface speeds (up to cavitation): a relative step.
  const double hs = 1e-4 * std::max({std::abs(in.shaft_speed), std::abs(in.ring_speed), 1.0});
  // A profile of n lobes on the ring varies as cos(n theta): truncation ~ (n 1e-4)^2.
  const double ha = 1e-4;

  // Forward differences start from the state itself (evaluated first, so that a floating
  // ring's outer film is solved there and reused by the journal's columns).
  const bool forward = differences == Differences::kForward;
  const Eigen::VectorXd base = forward ? outputs(evaluate(in, ws), n, ring) : Eigen::VectorXd();
  const auto column = [&](auto perturb, double step) {
    BearingInput plus = in, minus = in;
    perturb(plus, step);
    if (forward) return Eigen::VectorXd(-(outputs(evaluate(plus, ws), n, ring) - base) / step);
    perturb(minus, -step);
    return Eigen::VectorXd(
        -(outputs(evaluate(plus, ws), n, ring) - outputs(evaluate(minus, ws), n, ring)) /
        (2.0 * step));
  };
  BearingCoefficients k;
  const int n_out = n + (ring ? 1 : 0);
  k.stiffness.resize(n_out, n);
  k.damping.resize(n_out, n);
  for (int j = 0; j < n; ++j) {
    k.stiffness.col(j) = column([j](BearingInput& b, double d) { b.position(j) += d; }, h);
    k.damping.col(j) = column([j](BearingInput& b, double d) { b.velocity(j) += d; }, hv);
  }
  if (ring) {
    k.ring_speed = column([](BearingInput& b, double d) { b.ring_speed += d; }, hs);
    k.ring_angle = loads_depend_on_ring_angle()
                       ? column([](BearingInput& b, double d) { b.ring_angle += d; }, ha)
                       : Eigen::VectorXd::Zero(n_out);
  }
  return k;
}

double film_position_step(double clearance) { return 1e-4 * clearance; }

double film_velocity_step(double clearance, double shaft_speed) {
  return film_position_step(clearance) * std::max(std::abs(shaft_speed), 1.0);
}

std::unique_ptr<Bearing> make_bearing(const BearingSpec& spec) {
  switch (spec.kind) {
    case BearingKind::kLinear:
      return std::make_unique<LinearBearing>(spec.name, spec.linear);
    case BearingKind::kJournal:
      return std::make_unique<JournalBearing>(spec.name, film_of(spec, spec.film, "film"));
    case BearingKind::kFloatingRing:
      return std::make_unique<FloatingRingBearing>(
          spec.name, film_of(spec, spec.inner, "inner film"),
          film_of(spec, spec.outer, "outer film"), spec.ring_mass, spec.ring_polar_inertia);
  }
  throw std::logic_error("make_bearing: unknown bearing kind");
}

}  // namespace whirl
