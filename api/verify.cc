// verify(): the Campbell sweep and the seeded run-up of a case, their onsets and growth
// rates compared, and the verify summary of docs/design.md §5.
#include <cmath>

#include "api/case_requirements.h"
#include "api/internal.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

nlohmann::json number_json(double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); }

std::optional<double> optional_number(double x) { return std::isnan(x) ? std::nullopt : std::optional(x); }

}  // namespace

nlohmann::json verify_json(const std::string& name, const VerifyResult& v) {
  nlohmann::json growth = nlohmann::json::array();
  for (const GrowthComparison& g : v.growth_rates)
    growth.push_back({{"speed_hz", g.speed_hz}, {"measured_per_s", g.measured_per_s}, {"linear_per_s", g.linear_per_s}});
  const PerturbationSpec& p = v.perturbation;
  return {{"case", name},
          {"linear_onset_speed_hz", optional_json(v.linear_speed_hz)},
          {"runup_onset_speed_hz", optional_json(v.runup_speed_hz)},
          {"runup_growth_onset_speed_hz", optional_json(v.growth_onset_speed_hz)},
          {"runup_growth_line_onset_speed_hz", optional_json(v.growth_line_onset_speed_hz)},
          {"linear_frequency_hz", optional_json(v.linear_frequency_hz)},
          {"runup_frequency_hz", optional_json(v.runup_frequency_hz)},
          {"relative_difference", number_json(v.relative_difference)},
          {"threshold_relative_difference", number_json(v.threshold_relative_difference)},
          {"onset_compared", v.options.onset == VerifyOnset::kGrowth ? "growth" : "threshold"},
          {"unbalance", v.unbalance},
          {"tolerance", v.options.tolerance},
          {"growth_rates", growth},
          {"growth_difference", number_json(v.growth_difference)},
          {"growth_offset_per_s", number_json(v.growth_offset)},
          {"growth_tolerance", v.options.growth_tolerance},
          {"perturbation",
           p.enabled ? nlohmann::json{{"level", p.level},
                                      {"band", {p.band_low_hz, p.band_high_hz}},
                                      {"line_spacing_hz", p.line_spacing_hz},
                                      {"seed", p.seed}}
                     : nlohmann::json(nullptr)},
          {"linear_growth_efolds", number_json(v.linear_growth_efolds)},
          {"status", to_string(v.status)},
          {"message", v.message},
          {"agree", v.agree}};
}

nlohmann::json verify_summary_json(const std::string& case_name, const VerifyResult& v,
                                   const CampbellResult& campbell, const RunupResult& runup,
                                   const RunupAnalysis* analysis) {
  nlohmann::json summary = verify_json(case_name, v);
  summary["campbell"] = campbell_json(campbell);
  summary["runup"] = runup_json(runup, analysis);
  return summary;
}

VerifyAnalysis verify_of_model(const Model& model, const VerifyRequest& request,
                               const std::function<void(const CampbellResult&)>& between) {
  const CaseSpec& spec = model.spec;
  CampbellDiagram diagram = numerical_errors_named("verify: campbell sweep", [&] {
    return campbell_of_model(model, request.campbell);
  });
  if (between) between(diagram.data().result);
  // The linear analysis describes the autonomous system about the static equilibrium; the
  // run-up verifies that system unless the case keeps the unbalance ([verify] unbalance).
  std::optional<Model> autonomous;
  if (!spec.verify.unbalance && !spec.rotor.unbalance.empty()) autonomous = autonomous_model(spec);
  const Model& runup_model = autonomous ? *autonomous : model;
  const RunupSpec runup = verify_runup_spec(runup_model, spec.runup);
  auto run = std::make_shared<const RunupRecord::Data>(numerical_errors_named(
      "verify: run-up", [&] { return runup_of_model(runup_model, request.runup, runup); }));
  const RunupAnalysis* analysis = run->analysis ? &*run->analysis : nullptr;
  const VerifyOptions options{spec.verify.onset, spec.verify.tolerance, spec.verify.growth_tolerance};
  VerifyResult v = compare_onsets(diagram.data().result, run->result, analysis, options, runup.perturbation);
  v.unbalance = spec.verify.unbalance;
  return {std::move(diagram), std::move(run), std::move(v)};
}

Verification verify(const Case& c, const VerifyRequest& request) {
  const CaseSpec& spec = c.data().spec;
  require_case_parts(spec, "verify", {.runup = true, .campbell_speeds = request.campbell.speeds_hz.empty()});
  VerifyAnalysis a = verify_of_model(c.data().model(), request);
  const VerifyResult& v = a.result;
  const RunupAnalysis* analysis = a.runup->analysis ? &*a.runup->analysis : nullptr;
  std::vector<GrowthRateValue> growth;
  for (const GrowthComparison& g : v.growth_rates) growth.push_back({g.speed_hz, g.measured_per_s, g.linear_per_s});
  std::string json = verify_summary_json(spec.name, v, a.campbell.data().result, a.runup->result, analysis).dump(2);
  return {.status = to_string(v.status),
          .message = v.message,
          .agree = v.agree,
          .linear_onset_speed_hz = v.linear_speed_hz,
          .runup_onset_speed_hz = v.runup_speed_hz,
          .runup_growth_onset_speed_hz = v.growth_onset_speed_hz,
          .linear_frequency_hz = v.linear_frequency_hz,
          .runup_frequency_hz = v.runup_frequency_hz,
          .relative_difference = optional_number(v.relative_difference),
          .tolerance = v.options.tolerance,
          .linear_growth_efolds = optional_number(v.linear_growth_efolds),
          .growth_rates = std::move(growth),
          .campbell = a.campbell,
          .runup = RunupRecord(a.runup),
          .json = std::move(json)};
}

}  // namespace whirl
