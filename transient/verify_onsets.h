// The verify comparison (docs/design.md §4.10): does the linear onset of instability (a Campbell
// sweep) match the onset of subsynchronous whirl seen in the nonlinear run-up? It takes the
// results of both analyses; `whirl verify` and `whirl screen --verify-top` run them.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "stability/campbell.h"
#include "transient/onset_detection.h"
#include "transient/runup.h"

namespace whirl {

struct VerifyOptions {
  // Largest |runup onset - linear onset| / linear onset that still agrees (CaseSpec::verify).
  double tolerance = 0.15;
};

// kAgree and kDisagree compare two complete analyses; otherwise the run-up (first) or the
// Campbell sweep did not complete and the comparison is of what they found.
enum class VerifyStatus { kAgree, kDisagree, kRunupInterrupted, kRunupFailed, kCampbellFailed };
const char* to_string(VerifyStatus status);  // "agree", "disagree", "runup_interrupted", ...

struct VerifyResult {
  VerifyStatus status = VerifyStatus::kAgree;
  std::string message;  // what did not complete, where (empty for kAgree and kDisagree)
  // The onsets, absent where the analysis found none in the speed range.
  std::optional<double> linear_speed_hz, linear_frequency_hz, runup_speed_hz, runup_frequency_hz;
  // |runup - linear| / linear where both onsets exist, else NaN.
  double relative_difference = std::numeric_limits<double>::quiet_NaN();
  // Both onsets within the tolerance, or neither in the speed range (whatever the status).
  bool agree = false;
};

// analysis: the run-up's spectrogram analysis, null when the recording was too short.
VerifyResult compare_onsets(const CampbellResult& campbell, const RunupResult& runup,
                            const RunupAnalysis* analysis, const VerifyOptions& options);

}  // namespace whirl
