// Journal bearing: film kinematics from the journal state, film loads to journal forces.
#include "bearing/journal_bearing.h"

#include <cassert>

#include "bearing/film_evaluation.h"
#include "film/film_accuracy.h"

namespace whirl {
namespace {

struct JournalWorkspace final : BearingWorkspace {
  std::unique_ptr<FilmWorkspace> film;
};

}  // namespace

JournalBearing::JournalBearing(std::string name, std::unique_ptr<FilmModel> film)
    : Bearing(std::move(name)),
      film_(std::move(film)),
      geometry_(film_->spec()),
      where_("bearing '" + this->name() + "'") {}

std::unique_ptr<BearingWorkspace> JournalBearing::make_workspace() const {
  auto ws = std::make_unique<JournalWorkspace>();
  ws->film = film_->make_workspace();
  return ws;
}

FilmKinematics JournalBearing::kinematics(const BearingInput& in) const {
  FilmKinematics k;
  k.eccentricity = in.position.head<2>();
  k.eccentricity_rate = in.velocity.head<2>();
  k.omega_inner = in.shaft_speed;
  k.angle_inner = in.shaft_angle;
  return k;
}

BearingOutput JournalBearing::evaluate(const BearingInput& in, BearingWorkspace& ws) const {
  assert(dynamic_cast<JournalWorkspace*>(&ws) != nullptr);
  auto& w = static_cast<JournalWorkspace&>(ws);
  const FilmLoads loads = evaluate_film(*film_, kinematics(in), *w.film, where_);
  BearingOutput out;
  out.force.head<2>() = loads.force_on_inner;
  out.eccentricity_ratio[0] = loads.eccentricity_ratio;
  out.friction_torque[0] = loads.torque_on_inner;
  out.max_pressure[0] = loads.max_pressure;
  out.min_thickness[0] = loads.min_thickness;
  return out;
}

bool JournalBearing::films_open(const BearingInput& in) const {
  // h >= c_nom (1 - a) - |e| everywhere: below that no search for the minimum.
  const FilmSpec& spec = film_->spec();
  const double thinnest = spec.clearance * (1.0 - (spec.profile ? spec.profile->amplitude : 0.0));
  if (in.position.head<2>().norm() < thinnest) return true;
  return geometry_.min_thickness(kinematics(in)) > 0.0;
}

BearingOutput JournalBearing::tolerance_loads(const BearingOutput& loads) const {
  BearingOutput out;
  out.force.head<2>().setConstant(film_tolerance_force(*film_, loads.max_pressure[0]));
  return out;
}

}  // namespace whirl
