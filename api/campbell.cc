// campbell(): the sweep of a case, its public view and its JSON (docs/design.md §5).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "api/case_requirements.h"
#include "api/internal.h"
#include "transient/steady_state_linearizer.h"

namespace whirl {
namespace {

const char* refined_on(const Crossing& c) { return c.on_abscissa ? "spectral_abscissa" : "mode"; }

CrossingPoint crossing_point(const Crossing& c) {
  return {c.speed_hz, c.frequency_hz, c.mode_id, to_string(c.to), to_string(c.label),
          c.refined, c.appeared, refined_on(c)};
}

nlohmann::json crossing_json(const Crossing& c) {
  return {{"speed_hz", c.speed_hz}, {"frequency_hz", c.frequency_hz}, {"mode_id", c.mode_id},
          {"to", to_string(c.to)}, {"refined", c.refined}, {"appeared", c.appeared},
          {"refined_on", refined_on(c)}, {"label", to_string(c.label)}};
}

ModeCurve mode_curve(const TrackedMode& m) {
  ModeCurve curve{m.id, to_string(dominant_label(m)), m.frequency_hz, m.real_part, m.damping_ratio,
                  m.log_decrement, {}, {}};
  for (Whirl w : m.whirl) curve.whirl.push_back(to_string(w));
  for (ModeLabel l : m.label) curve.labels.push_back(to_string(l));
  return curve;
}

}  // namespace

std::vector<std::string> campbell_near_contact(const CampbellResult& result) {
  std::vector<std::string> lines;
  for (const ModalResult& m : result.modal)
    for (const std::string& film : m.near_contact)
      lines.push_back(fmt::format("speed {:g} Hz: {}", m.speed_hz, film));
  return lines;
}

void check_request_speeds(const std::vector<double>& speeds) {
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (!(std::isfinite(speeds[i]) && speeds[i] > 0) || (i > 0 && !(speeds[i] > speeds[i - 1])))
      throw InputError(fmt::format("speeds_hz = [{}]; expected finite speeds > 0 Hz, increasing",
                                   fmt::join(speeds, ", ")));
}

nlohmann::json campbell_json(const CampbellResult& result) {
  nlohmann::json modes = nlohmann::json::array();
  for (const TrackedMode& m : result.modes) {
    const ModeCurve c = mode_curve(m);
    modes.push_back({{"id", c.id}, {"frequency_hz", c.frequency_hz}, {"real_part", c.real_part},
                     {"damping_ratio", c.damping_ratio}, {"log_decrement", c.log_decrement},
                     {"whirl", c.whirl}, {"label", c.label}, {"labels", c.labels}});
  }
  nlohmann::json crossings = nlohmann::json::array();
  for (const Crossing& c : result.crossings) crossings.push_back(crossing_json(c));
  nlohmann::json failures = nlohmann::json::array();
  for (const SpeedStatus& s : result.status)
    if (!s.ok) failures.push_back(s.message);
  nlohmann::json near_contact = nlohmann::json::array();
  for (const std::string& line : campbell_near_contact(result)) near_contact.push_back(line);
  return {{"speeds_hz", result.speeds_hz},
          {"modes", modes},
          {"onset", result.onset ? crossing_json(*result.onset) : nlohmann::json(nullptr)},
          {"onset_below_range", result.onset_below_range},
          {"crossings", crossings},
          {"failures", failures},
          {"near_contact", near_contact}};
}

CampbellDiagram campbell_of_model(const Model& model, const CampbellRequest& request) {
  CampbellOptions options;
  options.speeds_hz = request.speeds_hz.empty() ? model.spec.campbell.speeds_hz : request.speeds_hz;
  options.modal.modes = model.spec.campbell.modes;
  options.threads = request.threads;
  options.progress = request.progress;
  auto data = std::make_shared<CampbellDiagram::Data>();
  data->case_name = model.spec.name;
  data->result = run_campbell(make_linearizer(model, linearizer_options(model.spec.campbell)), options);
  const CampbellResult& r = data->result;
  for (const TrackedMode& m : r.modes) data->modes.push_back(mode_curve(m));
  if (r.onset) data->onset = crossing_point(*r.onset);
  for (const Crossing& c : r.crossings) data->crossings.push_back(crossing_point(c));
  for (const SpeedStatus& s : r.status)
    if (!s.ok) data->failures.push_back(s.message);
  data->near_contact = campbell_near_contact(r);
  return CampbellDiagram(std::move(data));
}

CampbellDiagram campbell(const Case& c, const CampbellRequest& request) {
  if (request.speeds_hz.empty()) require_case_parts(c.data().spec, "campbell", {.campbell_speeds = true});
  check_request_speeds(request.speeds_hz);
  if (request.threads < 1) throw InputError(fmt::format("threads = {}; expected >= 1", request.threads));
  return numerical_errors_named("campbell sweep", [&] { return campbell_of_model(c.data().model(), request); });
}

CampbellDiagram::CampbellDiagram(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
const std::string& CampbellDiagram::case_name() const { return data_->case_name; }
const std::vector<double>& CampbellDiagram::speeds_hz() const { return data_->result.speeds_hz; }
const std::vector<ModeCurve>& CampbellDiagram::modes() const { return data_->modes; }
const std::optional<CrossingPoint>& CampbellDiagram::onset() const { return data_->onset; }
bool CampbellDiagram::onset_below_range() const { return data_->result.onset_below_range; }
const std::vector<CrossingPoint>& CampbellDiagram::crossings() const { return data_->crossings; }
const std::vector<std::string>& CampbellDiagram::failures() const { return data_->failures; }
const std::vector<std::string>& CampbellDiagram::near_contact() const { return data_->near_contact; }
bool CampbellDiagram::ok() const { return data_->result.ok(); }

std::string CampbellDiagram::to_json(int indent) const {
  nlohmann::json summary = campbell_json(data_->result);
  summary["case"] = data_->case_name;
  return summary.dump(indent);
}

}  // namespace whirl
