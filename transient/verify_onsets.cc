// Linear onset against run-up onset: the comparison and its status.
#include "transient/verify_onsets.h"

#include <cmath>

namespace whirl {
namespace {

// Why a sweep is not ok(): its first failed speed, else its first unrefined crossing.
std::string campbell_failure(const CampbellResult& campbell) {
  for (const SpeedStatus& s : campbell.status)
    if (!s.ok) return s.message;
  for (const Crossing& c : campbell.crossings)
    if (!c.refined && !c.appeared) return c.message;
  return "the Campbell sweep did not complete";
}

}  // namespace

const char* to_string(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::kAgree: return "agree";
    case VerifyStatus::kDisagree: return "disagree";
    case VerifyStatus::kRunupInterrupted: return "runup_interrupted";
    case VerifyStatus::kRunupFailed: return "runup_failed";
    case VerifyStatus::kCampbellFailed: return "campbell_failed";
  }
  return "?";
}

VerifyResult compare_onsets(const CampbellResult& campbell, const RunupResult& runup,
                            const RunupAnalysis* analysis, const VerifyOptions& options) {
  VerifyResult v;
  if (campbell.onset) {
    v.linear_speed_hz = campbell.onset->speed_hz;
    v.linear_frequency_hz = campbell.onset->frequency_hz;
  }
  if (analysis)
    if (const WhirlEvent* e = first_onset(*analysis)) {
      v.runup_speed_hz = e->speed_hz;
      v.runup_frequency_hz = e->frequency_hz;
    }
  if (v.linear_speed_hz && v.runup_speed_hz) {
    v.relative_difference = std::abs(*v.runup_speed_hz - *v.linear_speed_hz) / *v.linear_speed_hz;
    v.agree = v.relative_difference <= options.tolerance;
  } else {
    v.agree = !v.linear_speed_hz && !v.runup_speed_hz;  // both: no onset in the speed range
  }
  if (runup.status == RunupStatus::kInterrupted) {
    v.status = VerifyStatus::kRunupInterrupted;
    v.message = runup.message;
  } else if (runup.status != RunupStatus::kCompleted) {
    v.status = VerifyStatus::kRunupFailed;
    v.message = runup.message;
  } else if (!campbell.ok()) {
    v.status = VerifyStatus::kCampbellFailed;
    v.message = campbell_failure(campbell);
  } else {
    v.status = v.agree ? VerifyStatus::kAgree : VerifyStatus::kDisagree;
  }
  return v;
}

}  // namespace whirl
