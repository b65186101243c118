// verify(): the Campbell sweep and the run-up of a case, their onsets compared, and the
// verify summary of docs/design.md §5.
#include <cmath>

#include "api/case_requirements.h"
#include "api/internal.h"

namespace whirl {
namespace {

nlohmann::json optional_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json verify_json(const CaseSpec& spec, const VerifyResult& v, const CampbellResult& campbell,
                           const RunupResult& runup, const RunupAnalysis* analysis) {
  return {{"case", spec.name},
          {"linear_onset_speed_hz", optional_json(v.linear_speed_hz)},
          {"runup_onset_speed_hz", optional_json(v.runup_speed_hz)},
          {"linear_frequency_hz", optional_json(v.linear_frequency_hz)},
          {"runup_frequency_hz", optional_json(v.runup_frequency_hz)},
          {"relative_difference", std::isnan(v.relative_difference) ? nlohmann::json(nullptr)
                                                                    : nlohmann::json(v.relative_difference)},
          {"tolerance", spec.verify.tolerance},
          {"agree", v.agree},
          {"campbell", campbell_json(campbell)},
          {"runup", runup_json(runup, analysis)}};
}

Verification verify(const Case& c, const VerifyRequest& request) {
  const CaseSpec& spec = c.data().spec;
  require_case_parts(spec, "verify", {.runup = true, .campbell_speeds = request.campbell.speeds_hz.empty()});
  const Model& model = c.data().model();
  CampbellDiagram diagram = numerical_errors_named("verify: campbell sweep", [&] {
    return campbell_of_model(model, request.campbell);
  });
  auto run = std::make_shared<const RunupRecord::Data>(
      numerical_errors_named("verify: run-up", [&] { return runup_of_model(model, request.runup); }));
  const RunupAnalysis* analysis = run->analysis ? &*run->analysis : nullptr;
  const VerifyResult v = compare_onsets(diagram.data().result, run->result, analysis,
                                        VerifyOptions{spec.verify.tolerance});
  Verification out{to_string(v.status), v.agree, v.linear_speed_hz, v.runup_speed_hz,
                   v.linear_frequency_hz, v.runup_frequency_hz,
                   std::isnan(v.relative_difference) ? std::nullopt : std::optional(v.relative_difference),
                   spec.verify.tolerance, diagram, RunupRecord(run),
                   verify_json(spec, v, diagram.data().result, run->result, analysis).dump(2)};
  return out;
}

}  // namespace whirl
