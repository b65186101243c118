// What the public API (include/whirl/) hides: the data behind its opaque results, the
// analyses on a built Model, and the JSON documents of docs/design.md §5. Not installed:
// the CLI (src/cli) and the Python module use it to draw their artifacts.
#pragma once

#include <whirl/whirl.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "api/numerical_errors.h"
#include "film/film_model.h"
#include "io/case_spec.h"
#include "model/model.h"
#include "stability/bearing_analysis.h"
#include "stability/campbell.h"
#include "stability/screen_design.h"
#include "transient/onset_detection.h"
#include "transient/runup.h"
#include "transient/verify_onsets.h"
#include "transient/whirl_cycles.h"

namespace whirl {

struct Case::Data {
  CaseSpec spec;
  std::vector<std::string> overrides;
  const Model& model() const;  // built on first use, once for all copies and threads

 private:
  mutable std::mutex mutex_;
  mutable std::unique_ptr<Model> model_;
};

// The Case of a spec already read (the CLI reads it itself, to check --out first).
Case case_of(CaseSpec spec);

struct CampbellDiagram::Data {
  std::string case_name;
  CampbellResult result;
  std::vector<ModeCurve> modes;
  std::optional<CrossingPoint> onset;
  std::vector<CrossingPoint> crossings;
  std::vector<std::string> failures, near_contact;
};

struct RunupRecord::Data {
  std::string case_name;
  RunupResult result;
  std::optional<RunupAnalysis> analysis;  // absent when the recording is too short
  std::vector<WhirlEventValue> events;
};

struct BearingSweep::Data {
  std::string case_name;
  std::string film_name;
  FilmSpec spec;
  std::shared_ptr<const FilmModel> film;
  BearingAnalysisResult result;
  std::vector<BearingPointValue> points;
};

struct CycleAnalysis::Data {
  std::string case_name;
  CyclesResult result;
  std::vector<CycleValue> cycles;
  std::vector<HopfValue> hopf;
  std::vector<std::optional<bool>> equilibrium_stable;
  std::vector<std::map<std::string, double>> equilibrium_eps;
};

// Refuses what run_campbell cannot sweep: speeds <= 0 or not finite, not increasing.
void check_request_speeds(const std::vector<double>& speeds);

// The Campbell sweep of a model (request speeds, else the case's), linearized as the case says.
// These two let the core's exceptions through (the public functions translate them).
CampbellDiagram campbell_of_model(const Model& model, const CampbellRequest& request);
// The run-up of a model from its equilibrium at the start speed, and its analysis; runup
// replaces the case's [runup] (verify's, with the seeding perturbation on).
RunupRecord::Data runup_of_model(const Model& model, const RunupRequest& request,
                                 const std::optional<RunupSpec>& runup = std::nullopt);

// x as JSON, null when absent.
template <class T>
nlohmann::json optional_json(const std::optional<T>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json campbell_json(const CampbellResult& result);
// "speed S Hz: <film>" for every film at the contact limit (LinearSystem::near_contact).
std::vector<std::string> campbell_near_contact(const CampbellResult& result);
// The keys of README "whirl cycles" but "case".
nlohmann::json cycles_json(const CyclesResult& result);
nlohmann::json runup_json(const RunupResult& result, const RunupAnalysis* analysis);
// The model of a design (the case with the overrides); a combination the builders reject
// (std::invalid_argument) is bad input like the reader's verdicts: throws InputError.
Model build_design(const std::string& case_file, const std::vector<std::string>& overrides);
// One screen design: the case file read with the overrides, its Campbell sweep on one thread
// and its margins (design_margins); its own failure is in the result (kFailed, kInvalid).
ScreenDesignResult evaluate_design(const std::string& case_file, const std::vector<std::string>& overrides);
// A screen design's keys: status, message, stable, onset_speed_hz, min_damping_ratio,
// min_damping_speed_hz, wall_time_s and, for a swept design, onset_frequency_hz,
// onset_mode_id, onset_below_range, speeds_hz and min_damping_curve (null for none).
nlohmann::json design_result_json(const ScreenDesignResult& result);
// verify's analyses of a model: the Campbell sweep, the run-up with the seeding perturbation
// on (verify_runup_spec) and their comparison (compare_onsets). between(campbell) runs after
// the sweep, before the run-up (the CLI's progress text).
struct VerifyAnalysis {
  CampbellDiagram campbell;
  std::shared_ptr<const RunupRecord::Data> runup;
  VerifyResult result;
};
VerifyAnalysis verify_of_model(const Model& model, const VerifyRequest& request,
                               const std::function<void(const CampbellResult&)>& between = {});

// The verify keys of docs/design.md §5 (README, "whirl verify") of one result, and the
// summary: those keys with the campbell and runup parts.
nlohmann::json verify_json(const std::string& case_name, const VerifyResult& v);
nlohmann::json verify_summary_json(const std::string& case_name, const VerifyResult& v,
                                   const CampbellResult& campbell, const RunupResult& runup,
                                   const RunupAnalysis* analysis);

}  // namespace whirl
