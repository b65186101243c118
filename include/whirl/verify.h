// Does the linear onset of instability (Campbell sweep) match the onset of subsynchronous
// whirl in the nonlinear run-up (docs/design.md §4.10)?
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "whirl/campbell.h"
#include "whirl/runup.h"

namespace whirl {

struct VerifyRequest {
  CampbellRequest campbell;  // its speeds: empty, the case's
  RunupRequest runup;
};

// The run-up's measured whirl growth rate d ln A/dt beside Re lambda of the critical mode.
struct GrowthRateValue {
  double speed_hz = 0.0, measured_per_s = 0.0, linear_per_s = 0.0;
};

struct Verification {
  // "agree", "disagree", "inconclusive", "runup_interrupted", "runup_failed", "campbell_failed".
  std::string status;
  std::string message;  // why inconclusive or what failed; empty when the analyses agree
  bool agree = false;
  // runup_onset: where the whirl passes the threshold; runup_growth_onset: where its measured
  // growth rate crosses zero (lag-free).
  std::optional<double> linear_onset_speed_hz, runup_onset_speed_hz, runup_growth_onset_speed_hz;
  std::optional<double> linear_frequency_hz, runup_frequency_hz;
  std::optional<double> relative_difference;  // of the onset [verify].onset compares
  double tolerance = 0.0;                     // [verify].tolerance
  // The e-folds of growth the linear analysis predicts over the run-up (integral of
  // max(Re lambda, 0) dt; under 5 without a whirl: inconclusive); none above the sweep's range.
  std::optional<double> linear_growth_efolds;
  std::vector<GrowthRateValue> growth_rates;
  CampbellDiagram campbell;
  RunupRecord runup;
  std::string json;  // `whirl verify --json`
  std::string to_json() const { return json; }
};

// Throws InputError for a case without [runup] or [campbell].speeds.
Verification verify(const Case& c, const VerifyRequest& request = {});

}  // namespace whirl
