// cycles(): the whirl limit cycles of a case without unbalance, their public view and the
// JSON of `whirl cycles` (README "whirl cycles").
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "api/internal.h"

namespace whirl {
namespace {

// A finite number, or null (never NaN or inf in JSON).
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json multiplier_json(std::complex<double> mu) {
  return {{"abs", number(std::abs(mu))}, {"arg_deg", number(std::arg(mu) * 180.0 / std::numbers::pi)}};
}

nlohmann::json cycle_json(const WhirlCycle& c) {
  nlohmann::json j{{"speed_hz", c.speed_hz}, {"status", to_string(c.status)}};
  if (!c.message.empty()) j["message"] = c.message;
  if (!c.frequencies_hz.empty()) j["frequencies_hz"] = c.frequencies_hz;
  if (c.status != CycleStatus::kConverged) {
    for (const char* key : {"period_s", "whirl_frequency_hz", "stable"}) j[key] = nullptr;
    j["max_eps"] = nlohmann::json::object();
    j["floquet_multipliers"] = j["floquet_exponents_per_s"] = nlohmann::json::array();
    return j;
  }
  j["period_s"] = number(c.period_s);
  j["whirl_frequency_hz"] = number(c.whirl_frequency_hz);
  j["max_eps"] = nlohmann::json::object();
  for (const FilmEccentricity& e : c.max_eps) j["max_eps"][e.film] = number(e.value);
  j["floquet_multipliers"] = j["floquet_exponents_per_s"] = nlohmann::json::array();
  for (const auto& mu : c.floquet.nontrivial) j["floquet_multipliers"].push_back(multiplier_json(mu));
  for (double e : c.floquet.exponents) j["floquet_exponents_per_s"].push_back(number(e));
  j["trivial_multiplier"] = multiplier_json(c.floquet.trivial);
  j["trivial_multiplier_distance"] = number(c.floquet.trivial_distance);
  j["flow_direction_error"] = number(c.flow_direction_error);
  j["stable"] = c.stable;
  j["newton_iterations"] = c.newton_iterations;
  return j;
}

CycleValue cycle_value(const WhirlCycle& c) {
  CycleValue v;
  v.speed_hz = c.speed_hz;
  v.status = to_string(c.status);
  v.message = c.message;
  v.frequencies_hz = c.frequencies_hz;
  if (c.status != CycleStatus::kConverged) return v;
  v.period_s = c.period_s;
  v.whirl_frequency_hz = c.whirl_frequency_hz;
  for (const FilmEccentricity& e : c.max_eps) v.max_eps[e.film] = e.value;
  v.floquet_multipliers = c.floquet.nontrivial;
  v.floquet_exponents_per_s = c.floquet.exponents;
  v.trivial_multiplier = c.floquet.trivial;
  v.trivial_multiplier_distance = c.floquet.trivial_distance;
  v.stable = c.stable;
  v.newton_iterations = c.newton_iterations;
  v.flow_direction_error = c.flow_direction_error;
  return v;
}

HopfValue hopf_value(const HopfPoint& h) {
  HopfValue v{h.speed_hz, h.frequency_hz, h.type, h.fold_speed_hz, h.branch_speed_hz, {}, h.message};
  for (const WhirlCycle& c : h.branch) v.branch.push_back(cycle_value(c));
  return v;
}

std::optional<bool> equilibrium_stable(const CampbellResult& r, std::size_t k) {
  if (!r.status[k].ok) return std::nullopt;
  return r.modal[k].stable();
}

CycleOptions cycle_options(const CyclesRequest& request) {
  CycleOptions options;
  options.stop = request.stop;
  if (request.progress)
    options.progress = [progress = request.progress](const CycleProgress& p) {
      progress({p.stage, p.speed_hz, p.done, p.total, p.iteration});
    };
  return options;
}

}  // namespace

nlohmann::json cycles_json(const CyclesResult& r) {
  nlohmann::json j;
  j["unbalance"] = "off: the autonomous system (gravity and static loads kept)";
  j["cycles"] = nlohmann::json::array();
  for (const WhirlCycle& c : r.cycles) j["cycles"].push_back(cycle_json(c));
  j["hopf"] = nlohmann::json::array();
  for (const HopfPoint& h : r.hopf) {
    nlohmann::json hj{{"speed_hz", h.speed_hz}, {"frequency_hz", h.frequency_hz}, {"type", h.type}};
    hj["fold_speed_hz"] = h.fold_speed_hz ? number(*h.fold_speed_hz) : nlohmann::json(nullptr);
    hj["branch_speed_hz"] = h.branch_speed_hz ? number(*h.branch_speed_hz) : nlohmann::json(nullptr);
    if (!h.message.empty()) hj["message"] = h.message;
    hj["branch"] = nlohmann::json::array();
    for (const WhirlCycle& c : h.branch) hj["branch"].push_back(cycle_json(c));
    j["hopf"].push_back(hj);
  }
  nlohmann::json eq = nlohmann::json::array();
  for (std::size_t k = 0; k < r.campbell.speeds_hz.size(); ++k) {
    const std::optional<bool> stable = equilibrium_stable(r.campbell, k);
    nlohmann::json eps = nlohmann::json::object();
    if (k < r.equilibrium_eps.size())
      for (const FilmEccentricity& e : r.equilibrium_eps[k]) eps[e.film] = number(e.value);
    eq.push_back({{"speed_hz", r.campbell.speeds_hz[k]},
                  {"stable", stable ? nlohmann::json(*stable) : nlohmann::json(nullptr)},
                  {"eps", eps}});
  }
  j["equilibrium"] = eq;
  j["interrupted"] = r.interrupted;
  return j;
}

CycleAnalysis cycles(const Case& c, const CyclesRequest& request) {
  if (request.speeds_hz.empty()) throw InputError("speeds_hz = []; expected the speeds of the cycles, > 0 Hz, increasing");
  check_request_speeds(request.speeds_hz);
  if (request.threads < 1) throw InputError(fmt::format("threads = {}; expected >= 1", request.threads));
  CampbellOptions campbell;
  campbell.speeds_hz = request.speeds_hz;
  campbell.modal.modes = c.data().spec.campbell.modes;
  campbell.threads = request.threads;
  if (request.progress)
    campbell.progress = [progress = request.progress](int done, int total) { progress({"linear", 0.0, done, total}); };
  auto data = std::make_shared<CycleAnalysis::Data>();
  data->case_name = c.name();
  data->result = numerical_errors_named("cycles", [&] {
    return analyse_cycles(autonomous_model(c.data().spec), campbell, cycle_options(request));
  });
  const CyclesResult& r = data->result;
  for (const WhirlCycle& w : r.cycles) data->cycles.push_back(cycle_value(w));
  for (const HopfPoint& h : r.hopf) data->hopf.push_back(hopf_value(h));
  for (std::size_t k = 0; k < r.campbell.speeds_hz.size(); ++k) {
    data->equilibrium_stable.push_back(equilibrium_stable(r.campbell, k));
    std::map<std::string, double>& eps = data->equilibrium_eps.emplace_back();
    if (k < r.equilibrium_eps.size())
      for (const FilmEccentricity& e : r.equilibrium_eps[k]) eps[e.film] = e.value;
  }
  return CycleAnalysis(std::move(data));
}

CycleAnalysis::CycleAnalysis(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
const std::string& CycleAnalysis::case_name() const { return data_->case_name; }
const std::vector<CycleValue>& CycleAnalysis::cycles() const { return data_->cycles; }
const std::vector<HopfValue>& CycleAnalysis::hopf() const { return data_->hopf; }
const std::vector<std::optional<bool>>& CycleAnalysis::equilibrium_stable() const { return data_->equilibrium_stable; }
const std::vector<std::map<std::string, double>>& CycleAnalysis::equilibrium_eps() const { return data_->equilibrium_eps; }
bool CycleAnalysis::interrupted() const { return data_->result.interrupted; }

bool CycleAnalysis::ok() const {
  for (const CycleValue& c : data_->cycles)
    if (c.status == "failed") return false;
  return data_->result.campbell.ok();
}

std::string CycleAnalysis::to_json(int indent) const {
  nlohmann::json summary = cycles_json(data_->result);
  summary["case"] = data_->case_name;
  return summary.dump(indent);
}

}  // namespace whirl
