// Does the linear onset of instability (Campbell sweep) match the onset of subsynchronous
// whirl in the nonlinear run-up (docs/design.md §4.10)?
#pragma once

#include <optional>
#include <string>

#include "whirl/campbell.h"
#include "whirl/runup.h"

namespace whirl {

struct VerifyRequest {
  CampbellRequest campbell;  // its speeds: empty, the case's
  RunupRequest runup;
};

struct Verification {
  std::string status;  // "agree", "disagree", "runup_interrupted", "runup_failed", "campbell_failed"
  bool agree = false;
  std::optional<double> linear_onset_speed_hz, runup_onset_speed_hz;
  std::optional<double> linear_frequency_hz, runup_frequency_hz;
  std::optional<double> relative_difference;
  double tolerance = 0.0;  // [verify].tolerance
  CampbellDiagram campbell;
  RunupRecord runup;
  std::string json;  // `whirl verify --json`
  std::string to_json() const { return json; }
};

// Throws InputError for a case without [runup] or [campbell].speeds.
Verification verify(const Case& c, const VerifyRequest& request = {});

}  // namespace whirl
