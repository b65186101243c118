// screen(): designs of a case (override sets), each swept on one thread, ranked; their JSON.
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "api/internal.h"
#include "io/case_reader.h"
#include "parallel/worker_threads.h"

namespace whirl {

Model build_design(const std::string& case_file, const std::vector<std::string>& overrides) {
  const CaseSpec spec = read_case(case_file, overrides);
  try {
    return build_model(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

ScreenDesignResult evaluate_design(const std::string& case_file, const std::vector<std::string>& overrides) {
  const auto start = std::chrono::steady_clock::now();
  ScreenDesignResult r;
  const auto fail = [&r](DesignStatus status, const std::string& message) {
    r.status = status;
    r.message = message;
  };
  try {
    const Model model = build_design(case_file, overrides);
    r = design_margins(campbell_of_model(model, {}).data().result);  // one thread per design
  } catch (const InputError& e) {
    fail(DesignStatus::kInvalid, e.what());
  } catch (const FilmClosedError& e) {
    fail(DesignStatus::kFailed, fmt::format("film closed: {}", e.what()));
  } catch (const std::exception& e) {
    fail(DesignStatus::kFailed, e.what());
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

nlohmann::json design_result_json(const ScreenDesignResult& r) {
  nlohmann::json j = {{"status", to_string(r.status)},
                      {"message", r.message},
                      {"stable", r.stable},
                      {"onset_speed_hz", optional_json(r.onset_speed_hz)},
                      {"min_damping_ratio", optional_json(r.min_damping_ratio)},
                      {"min_damping_speed_hz", optional_json(r.min_damping_speed_hz)},
                      {"wall_time_s", r.wall_time_s}};
  if (r.swept) {
    nlohmann::json curve = nlohmann::json::array();
    for (double z : r.min_damping_curve)
      curve.push_back(std::isnan(z) ? nlohmann::json(nullptr) : nlohmann::json(z));
    j["onset_frequency_hz"] = optional_json(r.onset_frequency_hz);
    j["onset_mode_id"] = optional_json(r.onset_mode_id);
    j["onset_below_range"] = r.onset_below_range;
    j["speeds_hz"] = r.speeds_hz;
    j["min_damping_curve"] = curve;
  }
  return j;
}

ScreenReport screen(const Case& c, const ScreenRequest& request) {
  if (request.threads < 1) throw InputError(fmt::format("threads = {}; expected >= 1", request.threads));
  std::vector<ScreenDesign> designs(request.designs.size());
  parallel_for(static_cast<int>(designs.size()), request.threads, [&](int i) {
    std::vector<std::string> overrides = c.overrides();
    overrides.insert(overrides.end(), request.designs[i].begin(), request.designs[i].end());
    designs[i] = {static_cast<std::size_t>(i), request.designs[i], evaluate_design(c.file(), overrides)};
  });
  ScreenReport report;
  report.ranking = rank_designs(designs);
  nlohmann::json list = nlohmann::json::array();
  for (const ScreenDesign& d : designs) {
    const ScreenDesignResult& r = d.result;
    report.designs.push_back({d.overrides, to_string(r.status), r.message, r.stable, r.onset_speed_hz,
                              r.min_damping_ratio, r.min_damping_speed_hz});
    nlohmann::json entry = {{"index", d.index}, {"overrides", d.overrides}};
    entry.update(design_result_json(r));
    list.push_back(entry);
  }
  report.json = nlohmann::json{{"case", c.name()}, {"designs", list}, {"ranking", report.ranking}}.dump(2);
  return report;
}

}  // namespace whirl
