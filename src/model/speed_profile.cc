// Speed profiles of run-ups; see speed_profile.h.
#include "model/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

SpeedProfile::SpeedProfile(const RunupSpec& spec) : kind_(spec.profile) {
  require(std::isfinite(spec.speed_start_hz) && spec.speed_start_hz >= 0.0,
          fmt::format("runup.speed_start = {} Hz; expected a finite value >= 0", spec.speed_start_hz));
  omega_start_ = kTwoPi * spec.speed_start_hz;
  omega_end_ = omega_start_;
  if (kind_ == SpeedProfileKind::kLinear || kind_ == SpeedProfileKind::kCosine) {
    require(std::isfinite(spec.speed_end_hz) && spec.speed_end_hz >= 0.0,
            fmt::format("runup.speed_end = {} Hz; expected a finite value >= 0", spec.speed_end_hz));
    require(spec.hold >= 0.0, fmt::format("runup.hold = {} s; expected >= 0", spec.hold));
    require(spec.ramp_end > spec.hold,
            fmt::format("runup.ramp_end = {} s; expected > runup.hold = {} s", spec.ramp_end,
                        spec.hold));
    omega_end_ = kTwoPi * spec.speed_end_hz;
    t_hold_ = spec.hold;
    t_ramp_end_ = spec.ramp_end;
    // The cosine ramp is C1; only the linear ramp has acceleration jumps.
    if (kind_ == SpeedProfileKind::kLinear) breakpoints_ = {t_hold_, t_ramp_end_};
  } else if (kind_ == SpeedProfileKind::kTable) {
    const auto& t = spec.table_times;
    const auto& s = spec.table_speeds_hz;
    require(t.size() >= 2 && t.size() == s.size(),
            fmt::format("runup.table: {} times and {} speeds; expected two or more of each, "
                        "equally many", t.size(), s.size()));
    for (std::size_t i = 0; i < t.size(); ++i) {
      require(std::isfinite(s[i]) && s[i] >= 0.0,
              fmt::format("runup.table_speeds[{}] = {} Hz; expected a finite value >= 0", i, s[i]));
      require(i == 0 || t[i] > t[i - 1],
              fmt::format("runup.table_times[{}] = {} s; expected > table_times[{}] = {} s", i,
                          t[i], i - 1, i == 0 ? 0.0 : t[i - 1]));
    }
    require(t.front() >= 0.0,
            fmt::format("runup.table_times[0] = {} s; expected >= 0", t.front()));
    times_ = t;
    omegas_.resize(s.size());
    std::transform(s.begin(), s.end(), omegas_.begin(), [](double hz) { return kTwoPi * hz; });
    knot_angles_.assign(t.size(), 0.0);
    knot_angles_[0] = omegas_[0] * t[0];  // the first speed is held before the first knot
    for (std::size_t i = 1; i < t.size(); ++i)
      knot_angles_[i] = knot_angles_[i - 1] + 0.5 * (omegas_[i] + omegas_[i - 1]) * (t[i] - t[i - 1]);
    omega_start_ = omegas_.front();
    omega_end_ = omegas_.back();
    breakpoints_.assign(t.begin() + 1, t.end());
  }
}

SpeedProfile SpeedProfile::constant(double speed_hz) {
  RunupSpec spec;
  spec.profile = SpeedProfileKind::kConstant;
  spec.speed_start_hz = speed_hz;
  return SpeedProfile(spec);
}

double SpeedProfile::speed(double t) const {
  switch (kind_) {
    case SpeedProfileKind::kConstant:
      return omega_start_;
    case SpeedProfileKind::kLinear:
      if (t <= t_hold_) return omega_start_;
      if (t >= t_ramp_end_) return omega_end_;
      return omega_start_ + (omega_end_ - omega_start_) * (t - t_hold_) / (t_ramp_end_ - t_hold_);
    case SpeedProfileKind::kCosine:  // paper eq. (A1)
      if (t <= t_hold_) return omega_start_;
      if (t >= t_ramp_end_) return omega_end_;
      return omega_start_ + 0.5 * (omega_end_ - omega_start_) *
                                (1.0 - std::cos(std::numbers::pi * (t - t_hold_) /
                                                (t_ramp_end_ - t_hold_)));
    case SpeedProfileKind::kTable: {
      if (t <= times_.front()) return omegas_.front();
      if (t >= times_.back()) return omegas_.back();
      const auto i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
      const double s = (t - times_[i]) / (times_[i + 1] - times_[i]);
      return omegas_[i] + s * (omegas_[i + 1] - omegas_[i]);
    }
  }
  return omega_start_;
}

double SpeedProfile::acceleration(double t) const {
  switch (kind_) {
    case SpeedProfileKind::kConstant:
      return 0.0;
    case SpeedProfileKind::kLinear:
      if (t < t_hold_ || t >= t_ramp_end_) return 0.0;
      return (omega_end_ - omega_start_) / (t_ramp_end_ - t_hold_);
    case SpeedProfileKind::kCosine: {
      if (t <= t_hold_ || t >= t_ramp_end_) return 0.0;
      const double span = t_ramp_end_ - t_hold_;
      return 0.5 * (omega_end_ - omega_start_) * std::numbers::pi / span *
             std::sin(std::numbers::pi * (t - t_hold_) / span);
    }
    case SpeedProfileKind::kTable: {
      if (t < times_.front() || t >= times_.back()) return 0.0;
      const auto i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
      return (omegas_[i + 1] - omegas_[i]) / (times_[i + 1] - times_[i]);
    }
  }
  return 0.0;
}

double SpeedProfile::angle(double t) const {
  if (t <= 0.0) return omega_start_ * t;
  switch (kind_) {
    case SpeedProfileKind::kConstant:
      return omega_start_ * t;
    case SpeedProfileKind::kLinear:
    case SpeedProfileKind::kCosine: {
      if (t <= t_hold_) return omega_start_ * t;
      const double span = t_ramp_end_ - t_hold_;
      const double tau = std::min(t, t_ramp_end_) - t_hold_;
      const double d = omega_end_ - omega_start_;
      // Integral of the ramp from t_B to t_B + tau (eq. A1 integrated for the cosine).
      const double ramp_angle =
          kind_ == SpeedProfileKind::kLinear
              ? omega_start_ * tau + 0.5 * d * tau * tau / span
              : omega_start_ * tau +
                    0.5 * d * (tau - span / std::numbers::pi * std::sin(std::numbers::pi * tau / span));
      return omega_start_ * t_hold_ + ramp_angle + omega_end_ * std::max(0.0, t - t_ramp_end_);
    }
    case SpeedProfileKind::kTable: {
      if (t <= times_.front()) return omegas_.front() * t;
      if (t >= times_.back()) return knot_angles_.back() + omegas_.back() * (t - times_.back());
      const auto i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
      const double dt = t - times_[i];
      const double slope = (omegas_[i + 1] - omegas_[i]) / (times_[i + 1] - times_[i]);
      return knot_angles_[i] + omegas_[i] * dt + 0.5 * slope * dt * dt;
    }
  }
  return omega_start_ * t;
}

double SpeedProfile::max_speed() const {
  if (kind_ == SpeedProfileKind::kTable) return *std::max_element(omegas_.begin(), omegas_.end());
  return std::max(omega_start_, omega_end_);
}

// Every kind is monotone between its breakpoints, so the extremes lie at 0, until or a
// breakpoint before it.
std::pair<double, double> SpeedProfile::reached_speeds_hz(double until) const {
  double lo = speed(0.0), hi = lo;
  for (double t : breakpoints_) {
    if (t > until) break;
    lo = std::min(lo, speed(t));
    hi = std::max(hi, speed(t));
  }
  lo = std::min(lo, speed(until));
  hi = std::max(hi, speed(until));
  return {lo / (2.0 * std::numbers::pi), hi / (2.0 * std::numbers::pi)};
}

}  // namespace whirl
