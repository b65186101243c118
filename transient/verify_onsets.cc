// Linear onset against the run-up's whirl: the comparison and its status.
#include "transient/verify_onsets.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "transient/runup_perturbation.h"

namespace whirl {
namespace {

// verify's IDA position tolerance per metre of the smallest film clearance: a seeded whirl
// near atol is not protected by the error test, and low-order BDF steps held one flat at
// Re lambda = 23 1/s (docs/numerics.md, "Seeded growth: the seed, IDA's tolerance and the band").
constexpr double kAtolPerClearance = 1e-7;

// e-folds of linear growth a run-up needs to show an onset: from the seed past the growth
// band's floor (20 x the seed, 3 e-folds) through a few of its windows.
constexpr double kVisibleEfolds = 5.0;

// Why a sweep is not ok(): its first failed speed, else its first unrefined crossing.
std::string campbell_failure(const CampbellResult& campbell) {
  for (const SpeedStatus& s : campbell.status)
    if (!s.ok) return s.message;
  for (const Crossing& c : campbell.crossings)
    if (!c.refined && !c.appeared) return c.message;
  return "the Campbell sweep did not complete";
}

// Re lambda of the critical mode against speed: the sweep's points with a value and, for
// the onset's mode, the refined onset (Re lambda = 0 there), sorted by speed.
std::vector<std::pair<double, double>> critical_real_part(const CampbellResult& c) {
  std::vector<std::pair<double, double>> points;
  const int m = critical_mode_index(c);
  if (m < 0) return points;
  const TrackedMode& mode = c.modes[static_cast<std::size_t>(m)];
  for (std::size_t i = 0; i < c.speeds_hz.size() && i < mode.real_part.size(); ++i)
    if (std::isfinite(mode.real_part[i])) points.emplace_back(c.speeds_hz[i], mode.real_part[i]);
  if (c.onset && c.onset->mode_id == mode.id) points.emplace_back(c.onset->speed_hz, 0.0);
  std::sort(points.begin(), points.end());
  return points;
}

// Linear interpolation in points; NaN outside them.
double interpolate(const std::vector<std::pair<double, double>>& points, double x) {
  const auto hi = std::lower_bound(points.begin(), points.end(), std::make_pair(x, -std::numeric_limits<double>::infinity()));
  if (hi == points.end() || (hi == points.begin() && hi->first != x)) return std::nan("");
  if (hi->first == x) return hi->second;
  const auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

using RealPart = std::vector<std::pair<double, double>>;  // critical_real_part's points

void compare_growth(const RealPart& points, const RunupAnalysis* analysis, VerifyResult& v) {
  if (analysis == nullptr) return;
  double squared_difference = 0.0, squared_linear = 0.0;
  for (const GrowthSample& s : analysis->growth.samples) {
    const double linear = interpolate(points, s.speed_hz);
    if (std::isnan(linear)) continue;
    v.growth_rates.push_back({s.speed_hz, s.rate_per_s, linear});
    squared_difference += (s.rate_per_s - linear) * (s.rate_per_s - linear);
    squared_linear += linear * linear;
  }
  if (squared_linear > 0.0) v.growth_difference = std::sqrt(squared_difference / squared_linear);
  if (v.growth_rates.empty()) return;
  double offset = 0.0;
  for (const GrowthComparison& g : v.growth_rates) offset += g.measured_per_s - g.linear_per_s;
  v.growth_offset = offset / static_cast<double>(v.growth_rates.size());
}

// The lag-free onset anchored on the damping map: below the lowest measured rate, the nearest
// speed where Re lambda + growth_offset turns from <= 0 to > 0 (linear between the sweep's
// points). The rates lie tens of Hz above the onset where the whirl first clears 20x the seed;
// a straight line through them extrapolates their errors over that distance, the map's shape
// carries them over as offset / slope at its zero (docs/numerics.md).
std::optional<double> anchored_onset(const RealPart& points, const VerifyResult& v) {
  if (v.growth_rates.empty() || std::isnan(v.growth_offset)) return std::nullopt;
  double hi = v.growth_rates.front().speed_hz;
  for (const GrowthComparison& g : v.growth_rates) hi = std::min(hi, g.speed_hz);
  double shifted_hi = interpolate(points, hi) + v.growth_offset;
  if (!(shifted_hi > 0.0)) return std::nullopt;
  for (auto p = points.rbegin(); p != points.rend(); ++p) {
    if (p->first >= hi) continue;
    const double shifted = p->second + v.growth_offset;
    if (shifted <= 0.0) return p->first - shifted * (hi - p->first) / (shifted_hi - shifted);
    hi = p->first;
    shifted_hi = shifted;
  }
  return std::nullopt;  // the shifted map grows down to the sweep's first speed
}

// The time integral of max(Re lambda, 0) over the run-up's windows (trapezoids; speeds
// below the Campbell range count as no growth; NaN when a window lies above the range, where
// the linear analysis says nothing).
double linear_growth_efolds(const RealPart& points, const RunupAnalysis& analysis) {
  const Spectrogram& s = analysis.spectrogram;
  const auto rate = [&](std::size_t j) {
    const double r = interpolate(points, s.speeds_hz[j]);
    return std::isnan(r) ? 0.0 : std::max(r, 0.0);
  };
  if (points.empty()) return std::nan("");
  for (double speed : s.speeds_hz)
    if (speed > points.back().first) return std::nan("");
  double efolds = 0.0;
  for (std::size_t j = 1; j < s.times.size(); ++j) efolds += 0.5 * (rate(j) + rate(j - 1)) * (s.times[j] - s.times[j - 1]);
  return efolds;
}

double relative(const std::optional<double>& x, const std::optional<double>& reference) {
  return x && reference ? std::abs(*x - *reference) / *reference : std::nan("");
}


// Why a completed run-up and sweep cannot be compared, else empty: a falling speed, a run
// that ends before its whirl can show (fewer than kVisibleEfolds by Re lambda), or a whirl
// without windows of exponential growth where the lag-free onset is compared.
bool falling_speed(const RunupAnalysis& analysis) {
  const std::vector<double>& speeds = analysis.spectrogram.speeds_hz;
  return !speeds.empty() && speeds.back() < speeds.front();
}

std::string inconclusive_reason(const RunupAnalysis& analysis, const VerifyResult& v) {
  const Spectrogram& s = analysis.spectrogram;
  const double first = s.speeds_hz.empty() ? 0.0 : s.speeds_hz.front();
  const double last = s.speeds_hz.empty() ? 0.0 : s.speeds_hz.back();
  if (falling_speed(analysis))
    return fmt::format("the run-up's speed falls from {:.1f} to {:.1f} Hz: verify measures the onset on a rising "
                       "speed (a run-down shows the hysteresis of a subcritical onset: whirl cycles --runup)",
                       first, last);
  if (v.linear_speed_hz && !v.runup_speed_hz && !v.growth_onset_speed_hz &&
      v.linear_growth_efolds < kVisibleEfolds)
    return fmt::format("the run-up's last window is at {:.1f} Hz; by the linear analysis (onset {:.1f} Hz) its "
                       "whirl grows {:.1f} e-folds up to there, fewer than the {:.0f} a measurable onset needs: "
                       "extend the run-up past the onset (runup.speed_end, runup.duration)",
                       last, *v.linear_speed_hz, v.linear_growth_efolds, kVisibleEfolds);
  if (v.options.onset == VerifyOnset::kGrowth && v.runup_speed_hz && !v.growth_onset_speed_hz)
    return fmt::format("the run-up whirls (threshold onset {:.1f} Hz) but no window grows exponentially between "
                       "20 x the seed and 0.1 of the clearance, so it has no lag-free onset: a slower ramp "
                       "gives such windows, or [verify] onset = \"threshold\" compares the threshold onset",
                       *v.runup_speed_hz);
  return "";
}

// What disagrees: the onsets (or which analysis found none) and the growth rates.
std::string disagreement(const VerifyResult& v, const RunupAnalysis* analysis) {
  std::vector<std::string> parts;
  const std::optional<double>& compared =
      v.options.onset == VerifyOnset::kGrowth ? v.growth_onset_speed_hz : v.runup_speed_hz;
  const char* which = v.options.onset == VerifyOnset::kGrowth ? "lag-free" : "threshold";
  if (!v.onsets_agree) {
    if (compared && v.linear_speed_hz)
      parts.push_back(fmt::format("the run-up's {} onset {:.1f} Hz differs from the linear {:.1f} Hz by {:.1f} %, "
                                  "more than the tolerance {:.1f} %",
                                  which, *compared, *v.linear_speed_hz,
                                  100.0 * std::abs(*compared - *v.linear_speed_hz) / *v.linear_speed_hz,
                                  100.0 * v.options.tolerance));
    else if (compared)
      parts.push_back(fmt::format("the run-up's {} onset is {:.1f} Hz; the linear analysis finds no onset in its "
                                  "speeds", which, *compared));
    else if (std::isnan(v.linear_growth_efolds))
      parts.push_back(fmt::format("the linear onset is {:.1f} Hz but the run-up shows no whirl (it goes past the "
                                  "Campbell sweep's speeds, so the growth expected over it is not known: extend "
                                  "[campbell].speeds)", *v.linear_speed_hz));
    else
      parts.push_back(fmt::format("the linear onset is {:.1f} Hz (by Re lambda {:.1f} e-folds of growth over the "
                                  "run-up, up to {:.1f} Hz) but the run-up shows no whirl",
                                  *v.linear_speed_hz, v.linear_growth_efolds,
                                  analysis && !analysis->spectrogram.speeds_hz.empty()
                                      ? analysis->spectrogram.speeds_hz.back() : 0.0));
  }
  if (!v.growth_agree)
    parts.push_back(fmt::format("the measured growth rates differ from Re lambda by {:.2f} (RMS, relative), more "
                                "than growth_tolerance {:.2f}", v.growth_difference, v.options.growth_tolerance));
  std::string message;
  for (const std::string& p : parts) message += (message.empty() ? "" : "; ") + p;
  return message;
}

// The status and its message, by the runs' outcomes and the comparison in v.
void judge(const CampbellResult& campbell, const RunupResult& runup, const RunupAnalysis* analysis,
           VerifyResult& v) {
  if (runup.status == RunupStatus::kInterrupted) {
    v.status = VerifyStatus::kRunupInterrupted;
    v.message = runup.message;
  } else if (runup.status != RunupStatus::kCompleted) {
    v.status = VerifyStatus::kRunupFailed;
    v.message = runup.message;
  } else if (!campbell.ok()) {
    v.status = VerifyStatus::kCampbellFailed;
    v.message = campbell_failure(campbell);
  } else if (v.agree && !(analysis && falling_speed(*analysis))) {
    v.status = VerifyStatus::kAgree;
  } else if (std::string reason = analysis ? inconclusive_reason(*analysis, v) : ""; !reason.empty()) {
    v.status = VerifyStatus::kInconclusive;
    v.message = std::move(reason);
  } else {
    v.status = VerifyStatus::kDisagree;
    v.message = disagreement(v, analysis);
  }
}

}  // namespace

const char* to_string(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::kAgree: return "agree";
    case VerifyStatus::kDisagree: return "disagree";
    case VerifyStatus::kInconclusive: return "inconclusive";
    case VerifyStatus::kRunupInterrupted: return "runup_interrupted";
    case VerifyStatus::kRunupFailed: return "runup_failed";
    case VerifyStatus::kCampbellFailed: return "campbell_failed";
  }
  return "?";
}

RunupSpec verify_runup_spec(const Model& model, const RunupSpec& runup) {
  RunupSpec r = runup;
  if (!r.perturbation.given) r.perturbation.enabled = true;
  r.perturbation = with_level(model, r.perturbation);
  if (!r.perturbation.enabled) return r;  // an unseeded run-up keeps the case's numerics
  for (const BearingPlacement& b : model.bearings)
    for (double c : b.bearing->clearances()) r.atol = std::min(r.atol, kAtolPerClearance * c);
  return r;
}

int critical_mode_index(const CampbellResult& c) {
  int best = -1;
  double most = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.modes.size(); ++i) {
    if (c.onset && c.modes[i].id == c.onset->mode_id) return static_cast<int>(i);
    for (double r : c.modes[i].damping_ratio)
      if (!std::isnan(r) && -r > most) {
        most = -r;
        best = static_cast<int>(i);
      }
  }
  return best;
}

VerifyResult compare_onsets(const CampbellResult& campbell, const RunupResult& runup,
                            const RunupAnalysis* analysis, const VerifyOptions& options,
                            const PerturbationSpec& perturbation) {
  VerifyResult v;
  v.options = options;
  v.perturbation = perturbation;
  if (campbell.onset) {
    v.linear_speed_hz = campbell.onset->speed_hz;
    v.linear_frequency_hz = campbell.onset->frequency_hz;
  }
  if (analysis) {
    if (const WhirlEvent* e = first_onset(*analysis)) {
      v.runup_speed_hz = e->speed_hz;
      v.runup_frequency_hz = e->frequency_hz;
    }
    v.growth_line_onset_speed_hz = analysis->growth.onset_speed_hz;
  }
  const RealPart points = critical_real_part(campbell);
  compare_growth(points, analysis, v);
  const std::optional<double> anchored = anchored_onset(points, v);
  v.growth_onset_speed_hz = anchored ? anchored : v.growth_line_onset_speed_hz;
  const bool growth = options.onset == VerifyOnset::kGrowth;
  const std::optional<double>& compared = growth ? v.growth_onset_speed_hz : v.runup_speed_hz;
  v.relative_difference = relative(v.growth_onset_speed_hz, v.linear_speed_hz);
  v.threshold_relative_difference = relative(v.runup_speed_hz, v.linear_speed_hz);
  v.onsets_agree = v.linear_speed_hz || compared ? relative(compared, v.linear_speed_hz) <= options.tolerance
                                                 : true;  // neither has an onset
  if (v.linear_speed_hz && analysis) v.linear_growth_efolds = linear_growth_efolds(points, *analysis);
  // Nothing to compare (no growth, or no linear value at its speeds) is left to the onsets;
  // the threshold comparison reports the growth rates without judging them.
  v.growth_agree = !growth || std::isnan(v.growth_difference) || v.growth_difference <= options.growth_tolerance;
  v.agree = v.onsets_agree && v.growth_agree;
  judge(campbell, runup, analysis, v);
  return v;
}

}  // namespace whirl
