// The verify comparison (docs/design.md §4.10): does the linear analysis (a Campbell sweep)
// match the subsynchronous whirl of the nonlinear run-up? Two checks: the lag-free onset,
// where the run-up's measured growth rate crosses zero, against the linear onset; and the
// measured growth rates against Re lambda of the critical mode at the same speeds. The
// lag-free onset is the zero of Re lambda + the rates' mean offset from it (the damping map's
// shape carries the rates down to their zero); without rates in the sweep's range, the zero
// of the straight line fitted to them (whirl_growth.h). The threshold-crossing onset is
// reported beside them. It takes the results of both analyses; `whirl verify` and
// `whirl screen --verify-top` run them.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "stability/campbell.h"
#include "transient/onset_detection.h"
#include "transient/runup.h"

namespace whirl {

struct VerifyOptions {
  VerifyOnset onset = VerifyOnset::kGrowth;  // the run-up onset compared (CaseSpec::verify)
  // Largest |run-up onset - linear onset| / linear onset that still agrees (CaseSpec::verify).
  double tolerance = 0.05;
  // Largest RMS(measured - linear) / RMS(linear) of the growth rates that still agrees.
  double growth_tolerance = 0.25;
};

// kAgree and kDisagree compare two complete analyses; otherwise the run-up (first) or the
// Campbell sweep did not complete and the comparison is of what they found.
// kInconclusive: the run-up shows no onset, and by the linear analysis its whirl grows too
// little within the run to show one (the run-up ends at or just past the linear onset).
enum class VerifyStatus { kAgree, kDisagree, kInconclusive, kRunupInterrupted, kRunupFailed, kCampbellFailed };
const char* to_string(VerifyStatus status);  // "agree", "disagree", "inconclusive", ...

struct GrowthComparison {
  double speed_hz = 0.0;
  double measured_per_s = 0.0;  // d ln A / dt of the run-up's whirl
  double linear_per_s = 0.0;    // Re lambda of the critical mode, interpolated in speed
};

struct VerifyResult {
  VerifyStatus status = VerifyStatus::kAgree;
  std::string message;  // what did not complete, where, or why inconclusive (else empty)
  // The onsets, absent where the analysis found none in the speed range: linear, the
  // run-up's threshold crossing (lags the linear one), and the run-up's lag-free one.
  std::optional<double> linear_speed_hz, linear_frequency_hz, runup_speed_hz, runup_frequency_hz;
  std::optional<double> growth_onset_speed_hz;
  // The zero of the straight rate line measure_growth fits to ln A alone (reported; the
  // lag-free onset where no rate lies in the sweep's range).
  std::optional<double> growth_line_onset_speed_hz;
  // Mean of measured - linear over growth_rates, 1/s: the shift of the damping map whose zero
  // is the anchored lag-free onset (NaN without growth rates).
  double growth_offset = std::numeric_limits<double>::quiet_NaN();
  // |growth onset - linear| / linear where both onsets exist, else NaN; the same for the
  // threshold-crossing onset (reported, not compared).
  double relative_difference = std::numeric_limits<double>::quiet_NaN();
  double threshold_relative_difference = std::numeric_limits<double>::quiet_NaN();
  // The growth rates at the run-up's linear-growth windows inside the Campbell range and
  // RMS(measured - linear) / RMS(linear) over them (NaN without any).
  std::vector<GrowthComparison> growth_rates;
  double growth_difference = std::numeric_limits<double>::quiet_NaN();
  bool onsets_agree = false;  // within tolerance, or neither analysis has an onset
  bool growth_agree = false;  // within growth_tolerance, or no growth to compare
  bool agree = false;         // both (whatever the status)
  // The e-folds the linear analysis predicts the whirl to grow over the run-up's windows,
  // the time integral of max(Re lambda, 0) along its speeds (NaN without a linear onset or
  // when the run-up goes past the Campbell range).
  double linear_growth_efolds = std::numeric_limits<double>::quiet_NaN();
  VerifyOptions options;      // the tolerances used
  PerturbationSpec perturbation;  // the run-up's seeding force
  bool unbalance = false;         // whether the run-up kept the rotor's unbalance
};

// The run-up verify makes: the case's, with the seeding perturbation on unless the case
// switches it off ([runup.perturbation] enabled = false) and its level resolved
// (with_level), and, when seeded, IDA's position tolerance atol at most 1e-7 of the smallest
// film clearance, so that IDA resolves the seeded whirl (docs/numerics.md, "Seeded growth: the
// seed, IDA's tolerance and the band").
RunupSpec verify_runup_spec(const Model& model, const RunupSpec& runup);

// Index into campbell.modes of the mode whose onset is compared, else of the least damped
// one; -1 without modes.
int critical_mode_index(const CampbellResult& campbell);

// analysis: the run-up's spectrogram analysis, null when the recording was too short.
// perturbation: the seeding force the run-up had (reported).
VerifyResult compare_onsets(const CampbellResult& campbell, const RunupResult& runup,
                            const RunupAnalysis* analysis, const VerifyOptions& options,
                            const PerturbationSpec& perturbation = {});

}  // namespace whirl
