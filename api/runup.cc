// runup(): a case's run-up from its equilibrium, its analysis, public view and JSON.
#include <fmt/format.h>

#include "api/case_requirements.h"
#include "api/internal.h"
#include "stability/operating_point.h"

namespace whirl {
namespace {

void tell(const RunupRequest& request, const std::string& text) {
  if (request.note) request.note(text);
}

std::vector<WhirlEventValue> event_values(const std::optional<RunupAnalysis>& analysis) {
  std::vector<WhirlEventValue> events;
  if (analysis)
    for (const WhirlEvent& e : analysis->events)
      events.push_back({to_string(e.kind), e.speed_hz, e.time_s, e.frequency_hz, e.amplitude, e.channel});
  return events;
}

}  // namespace

RunupRecord::Data runup_of_model(const Model& model, const RunupRequest& request,
                                 const std::optional<RunupSpec>& runup) {
  RunupOptions options;
  options.runup = runup;
  const RunupSpec& spec = runup ? *runup : model.spec.runup;
  // Start from the static equilibrium at the start speed (consistent initial conditions);
  // where there is none, from rest with the integrator's settling phase, and say so.
  try {
    ModelWorkspace ws = model.make_workspace();
    options.initial_state = equilibrium_state(model, spec.speed_start_hz, ws);
  } catch (const EquilibriumError& e) {
    tell(request, fmt::format("run-up starts from rest: {}", e.what()));
  }
  options.output_dir = request.output_dir;
  options.quiet = true;  // progress goes to request.progress
  options.stop = request.stop;
  options.progress_interval = request.progress_interval_s;
  options.threads = request.threads;
  // Stopped during the start (reading, equilibrium): no settling phase from rest, which
  // polls no flag; the run ends at its first sample and writes what it has.
  if (request.stop && request.stop->load()) options.settle_time = 0.0;
  if (request.progress)
    options.progress = [&request](const RunupProgress& p) {
      request.progress({p.time, p.duration, p.speed_hz, p.steps});
    };
  RunupRecord::Data data;
  data.case_name = model.spec.name;
  data.result = run_runup(model, options);
  if (data.result.status != RunupStatus::kCompleted)
    tell(request, fmt::format("run-up {}: {}", to_string(data.result.status), data.result.message));
  try {
    data.analysis = analyze_runup(data.result.recording, model, spec.sample_rate);
  } catch (const std::invalid_argument& e) {
    tell(request, fmt::format("no spectrogram: {}", e.what()));
  }
  data.events = event_values(data.analysis);
  return data;
}

RunupRecord runup(const Case& c, const RunupRequest& request) {
  require_case_parts(c.data().spec, "runup", {.runup = true});
  return RunupRecord(std::make_shared<const RunupRecord::Data>(
      numerical_errors_named("run-up", [&] { return runup_of_model(c.data().model(), request); })));
}

nlohmann::json runup_json(const RunupResult& result, const RunupAnalysis* analysis) {
  nlohmann::json onsets = nlohmann::json::array(), events = nlohmann::json::array();
  if (analysis) {
    for (const WhirlEvent& e : analysis->events) {
      const nlohmann::json event = {{"kind", to_string(e.kind)}, {"speed_hz", e.speed_hz},
                                    {"time_s", e.time_s},        {"frequency_hz", e.frequency_hz},
                                    {"amplitude", e.amplitude},  {"channel", e.channel}};
      events.push_back(event);
      if (e.kind == WhirlEventKind::kOnset)
        onsets.push_back({{"speed_hz", e.speed_hz}, {"time_s", e.time_s},
                          {"frequency_hz", e.frequency_hz}, {"channel", e.channel}});
    }
  }
  const RunupStatistics& s = result.statistics;
  nlohmann::json summary = {
      {"status", to_string(result.status)},
      {"message", result.message},
      {"end_time_s", result.end_time},
      {"onsets", onsets},
      {"events", events},
      {"steps", s.steps},
      {"statistics",
       {{"steps", s.steps},
        {"residual_evaluations", s.residual_evaluations},
        {"jacobian_evaluations", s.jacobian_evaluations},
        {"error_test_failures", s.error_test_failures},
        {"nonlinear_iterations", s.nonlinear_iterations},
        {"nonlinear_convergence_failures", s.nonlinear_convergence_failures},
        {"massless_iterations", s.massless_iterations},
        {"massless_balances", s.massless_balances},
        {"massless_jacobians", s.massless_jacobians},
        {"velocity_tolerance_frequency_rad_s", s.velocity_tolerance_frequency},
        {"unknowns", s.unknowns},
        {"linear_solver", s.sparse ? "klu" : "dense"}}},
      {"wall_time_s", result.wall_time_s},
      {"files", result.files}};
  if (result.film_closed)
    summary["film_closed"] = {{"time_s", result.film_closed->time},
                              {"speed_hz", result.film_closed->speed_hz},
                              {"bearing", result.film_closed->bearing},
                              {"eccentricity_ratio", result.film_closed->eccentricity_ratio}};
  return summary;
}

RunupRecord::RunupRecord(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
const std::string& RunupRecord::case_name() const { return data_->case_name; }
std::string RunupRecord::status() const { return to_string(data_->result.status); }
const std::string& RunupRecord::message() const { return data_->result.message; }
double RunupRecord::end_time_s() const { return data_->result.end_time; }
const std::vector<WhirlEventValue>& RunupRecord::events() const { return data_->events; }

std::vector<std::string> RunupRecord::channel_names() const {
  std::vector<std::string> names;
  for (const Channel& c : data_->result.recording.channels()) names.push_back(c.name);
  return names;
}

std::vector<std::string> RunupRecord::channel_units() const {
  std::vector<std::string> units;
  for (const Channel& c : data_->result.recording.channels()) units.push_back(c.unit);
  return units;
}

std::vector<double> RunupRecord::column(const std::string& channel) const {
  const Recording& r = data_->result.recording;
  if (!r.has(channel)) {
    std::string names;
    for (const Channel& c : r.channels()) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError(fmt::format("channel '{}'; expected one of the recorded channels ({})", channel, names));
  }
  return r.column(channel);
}

std::vector<WhirlEventValue> RunupRecord::onsets() const {
  std::vector<WhirlEventValue> onsets;
  for (const WhirlEventValue& e : data_->events)
    if (e.kind == "onset") onsets.push_back(e);
  return onsets;
}

std::string RunupRecord::to_json(int indent) const {
  nlohmann::json summary = runup_json(data_->result, data_->analysis ? &*data_->analysis : nullptr);
  summary["case"] = data_->case_name;
  return summary.dump(indent);
}

}  // namespace whirl
