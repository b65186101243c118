// Floating ring bearing: kinematics of both films from the journal and ring states, and
// the loads on shaft and ring.
#include "bearing/floating_ring_bearing.h"

#include <fmt/format.h>

#include <cassert>
#include <cmath>
#include <stdexcept>

#include "bearing/film_evaluation.h"
#include "film/film_accuracy.h"

namespace whirl {
namespace {

// outer_loads: the outer film's loads at outer_state, the last state it was solved at.
struct FloatingRingWorkspace final : BearingWorkspace {
  std::unique_ptr<FilmWorkspace> inner, outer;
  bool outer_known = false;
  FilmKinematics outer_state;
  FilmLoads outer_loads;
};

bool same_state(const FilmKinematics& a, const FilmKinematics& b) {
  return a.eccentricity == b.eccentricity && a.eccentricity_rate == b.eccentricity_rate &&
         a.omega_inner == b.omega_inner && a.omega_outer == b.omega_outer &&
         a.angle_inner == b.angle_inner && a.angle_outer == b.angle_outer;
}

}  // namespace

FloatingRingBearing::FloatingRingBearing(std::string name, std::unique_ptr<FilmModel> inner,
                                         std::unique_ptr<FilmModel> outer, double ring_mass,
                                         double ring_polar_inertia)
    : Bearing(std::move(name)),
      inner_(std::move(inner)),
      outer_(std::move(outer)),
      ring_mass_(ring_mass),
      ring_polar_inertia_(ring_polar_inertia),
      where_inner_("bearing '" + this->name() + "', inner film"),
      where_outer_("bearing '" + this->name() + "', outer film") {
  if (!(ring_mass >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("bearing '{}': ring_mass = {} kg; expected >= 0", this->name(), ring_mass));
  }
  if (!(ring_polar_inertia >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("bearing '{}': ring_polar_inertia = {} kg m^2; expected >= 0", this->name(),
                    ring_polar_inertia));
  }
  const double bore = inner_->spec().radius + inner_->spec().clearance;
  if (!(outer_->spec().radius > bore)) {
    throw std::invalid_argument(fmt::format(
        "bearing '{}': outer.radius = {} m (ring outer radius); expected > the ring bore "
        "radius inner.radius + inner.clearance = {} m",
        this->name(), outer_->spec().radius, bore));
  }
}

bool FloatingRingBearing::loads_depend_on_ring_angle() const {
  // The ring is the bore of the inner film and the journal of the outer film.
  const auto on_ring = [](const FilmSpec& f, ProfileSurface ring_surface) {
    return f.profile && f.profile->amplitude > 0.0 && f.profile->surface == ring_surface;
  };
  return on_ring(inner_->spec(), ProfileSurface::kBore) ||
         on_ring(outer_->spec(), ProfileSurface::kJournal);
}

std::vector<double> FloatingRingBearing::clearances() const {
  return {inner_->spec().clearance, outer_->spec().clearance};
}

std::unique_ptr<BearingWorkspace> FloatingRingBearing::make_workspace() const {
  auto ws = std::make_unique<FloatingRingWorkspace>();
  ws->inner = inner_->make_workspace();
  ws->outer = outer_->make_workspace();
  return ws;
}

BearingOutput FloatingRingBearing::evaluate(const BearingInput& in, BearingWorkspace& ws) const {
  assert(dynamic_cast<FloatingRingWorkspace*>(&ws) != nullptr);
  auto& w = static_cast<FloatingRingWorkspace&>(ws);
  FilmKinematics ki;  // shaft journal in the ring bore
  ki.eccentricity = in.position.head<2>() - in.position.segment<2>(2);
  ki.eccentricity_rate = in.velocity.head<2>() - in.velocity.segment<2>(2);
  ki.omega_inner = in.shaft_speed;
  ki.omega_outer = in.ring_speed;
  ki.angle_inner = in.shaft_angle;
  ki.angle_outer = in.ring_angle;
  FilmKinematics ko;  // ring in the housing
  ko.eccentricity = in.position.segment<2>(2);
  ko.eccentricity_rate = in.velocity.segment<2>(2);
  ko.omega_inner = in.ring_speed;
  ko.angle_inner = in.ring_angle;
  const FilmLoads li = evaluate_film(*inner_, ki, *w.inner, where_inner_);
  // The outer film sees only the ring: the difference columns of the journal's position and
  // velocity (Bearing::coefficients) leave its state bit for bit unchanged, and its loads are
  // reused rather than solved again (docs/numerics.md, "Floating rings: the outer film reused").
  if (!w.outer_known || !same_state(ko, w.outer_state)) {
    w.outer_known = false;
    w.outer_loads = evaluate_film(*outer_, ko, *w.outer, where_outer_);
    w.outer_state = ko;
    w.outer_known = true;
  }
  const FilmLoads& lo = w.outer_loads;

  BearingOutput out;
  out.force.head<2>() = li.force_on_inner;
  out.force.segment<2>(2) = lo.force_on_inner - li.force_on_inner;
  out.ring_torque = li.torque_on_outer + lo.torque_on_inner;
  out.eccentricity_ratio[0] = li.eccentricity_ratio;
  out.eccentricity_ratio[1] = lo.eccentricity_ratio;
  out.friction_torque[0] = li.torque_on_inner;
  out.friction_torque[1] = lo.torque_on_inner;
  out.max_pressure[0] = li.max_pressure;
  out.max_pressure[1] = lo.max_pressure;
  out.min_thickness[0] = li.min_thickness;
  out.min_thickness[1] = lo.min_thickness;
  return out;
}

// The inner film acts on the journal and the ring, the outer one on the ring; the torque
// on the ring is resolved to the solve tolerances of both films' friction torques.
BearingOutput FloatingRingBearing::tolerance_loads(const BearingOutput& loads) const {
  const double inner = film_tolerance_force(*inner_, loads.max_pressure[0]);
  const double outer = film_tolerance_force(*outer_, loads.max_pressure[1]);
  BearingOutput out;
  out.force.head<2>().setConstant(inner);
  out.force.segment<2>(2).setConstant(inner + outer);
  out.ring_torque = inner_->solve_tolerance() * std::abs(loads.friction_torque[0]) +
                    outer_->solve_tolerance() * std::abs(loads.friction_torque[1]);
  return out;
}

}  // namespace whirl
