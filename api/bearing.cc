// bearing(): one film's equilibrium and coefficients per speed, and their JSON.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "api/internal.h"

namespace whirl {
namespace {

struct SelectedFilm {
  const FilmSpec& spec;
  std::string name;  // "BEARING" or "BEARING.inner|outer"
};

// The film of request.bearing (the first fluid-film bearing if empty) and request.film.
SelectedFilm select_film(const CaseSpec& spec, const BearingRequest& r) {
  for (const BearingSpec& b : spec.bearings) {
    if (!r.bearing.empty() && b.name != r.bearing) continue;
    if (b.kind == BearingKind::kJournal) {
      if (!r.film.empty())
        throw InputError(fmt::format("--film = '{}'; bearing '{}' is a journal bearing (one film): "
                                     "expected no --film, which selects a floating ring's inner or "
                                     "outer film", r.film, b.name));
      return {b.film, b.name};
    }
    if (b.kind == BearingKind::kFloatingRing) {
      if (r.film.empty() || r.film == "inner") return {b.inner, b.name + ".inner"};
      if (r.film == "outer") return {b.outer, b.name + ".outer"};
      throw InputError(fmt::format("--film = '{}'; expected inner or outer", r.film));
    }
    if (!r.bearing.empty())
      throw InputError(fmt::format("--bearing = '{}' is a linear bearing; expected a journal or "
                                   "floating_ring bearing", r.bearing));
  }
  std::string names;
  for (const BearingSpec& b : spec.bearings) names += (names.empty() ? "" : ", ") + b.name;
  throw InputError(fmt::format("--bearing = '{}'; {}: expected one of the fluid-film bearings ({})",
                               r.bearing, spec.file, names));
}

const char* status_name(BearingPointStatus s) {
  switch (s) {
    case BearingPointStatus::kConverged: return "converged";
    case BearingPointStatus::kEccentricityLimit: return "eccentricity_limit";
    case BearingPointStatus::kNotConverged: return "not_converged";
  }
  return "?";
}

BearingPointValue point_value(const BearingPoint& p) {
  const auto entries = [](const Eigen::Matrix2d& m) {
    return std::array<double, 4>{m(0, 0), m(0, 1), m(1, 0), m(1, 1)};
  };
  return {p.speed_hz, p.load_n, status_name(p.status), p.message, p.eccentricity_ratio,
          p.attitude_angle_deg, p.sommerfeld_number, p.max_pressure_pa, p.friction_torque_nm,
          entries(p.stiffness), entries(p.damping)};
}

nlohmann::json matrix_json(const std::array<double, 4>& m) { return {{m[0], m[1]}, {m[2], m[3]}}; }

}  // namespace

BearingSweep bearing(const Case& c, const BearingRequest& request) {
  const CaseSpec& spec = c.data().spec;
  const SelectedFilm selected = select_film(spec, request);
  for (double s : request.speeds_hz)
    if (!(s > 0)) throw InputError(fmt::format("--speeds = [{}]; expected speeds > 0 Hz", fmt::join(request.speeds_hz, ",")));
  if (request.speeds_hz.empty()) throw InputError("--speeds: expected at least one speed");
  if (!(request.load_n > 0)) throw InputError(fmt::format("--load = {} N; expected > 0", request.load_n));
  auto data = std::make_shared<BearingSweep::Data>();
  data->case_name = spec.name;
  data->film_name = selected.name;
  data->spec = selected.spec;
  data->film = make_film_model(data->spec);  // the film may refer to its spec
  BearingAnalysisOptions options;
  options.speeds_hz = request.speeds_hz;
  options.load = request.load_n;
  if (spec.rotor.gravity.norm() > 0) options.load_direction = spec.rotor.gravity.normalized();
  data->result = numerical_errors_named(fmt::format("bearing {} equilibrium", selected.name),
                                        [&] { return analyze_bearing(*data->film, options); });
  for (const BearingPoint& p : data->result.points) data->points.push_back(point_value(p));
  return BearingSweep(std::move(data));
}

BearingSweep::BearingSweep(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
const std::string& BearingSweep::film_name() const { return data_->film_name; }
const std::vector<BearingPointValue>& BearingSweep::points() const { return data_->points; }
bool BearingSweep::all_converged() const { return data_->result.all_converged(); }

std::string BearingSweep::to_json(int indent) const {
  nlohmann::json summary = {{"case", data_->case_name}, {"points", nlohmann::json::array()}};
  for (const BearingPointValue& p : data_->points) {
    nlohmann::json point = {{"speed_hz", p.speed_hz}, {"load_n", p.load_n}, {"status", p.status}};
    if (p.status == "converged")
      point.update({{"eccentricity_ratio", p.eccentricity_ratio},
                    {"attitude_angle_deg", p.attitude_angle_deg},
                    {"sommerfeld_number", p.sommerfeld_number},
                    {"max_pressure_pa", p.max_pressure_pa},
                    {"friction_torque_nm", p.friction_torque_nm},
                    {"stiffness", matrix_json(p.stiffness)},
                    {"damping", matrix_json(p.damping)}});
    else
      point["message"] = p.message;
    summary["points"].push_back(point);
  }
  return summary.dump(indent);
}

}  // namespace whirl
