// The stability margin of one design and the order of designs.
#include "stability/screen_design.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace whirl {
namespace {

std::optional<double> unless_nan(double x) { return std::isnan(x) ? std::nullopt : std::optional<double>(x); }

// The first failed speed's message, with the count of the others.
std::optional<std::string> failure_note(const CampbellResult& c) {
  int failed = 0;
  std::string first;
  for (const SpeedStatus& s : c.status)
    if (!s.ok && failed++ == 0) first = s.message;
  if (failed == 0) return std::nullopt;
  return failed == 1 ? first : fmt::format("{} (and {} more speeds failed)", first, failed - 1);
}

// 0 stable, 1 unstable, 2 failed, 3 invalid.
int rank_class(const ScreenDesignResult& r) {
  switch (r.status) {
    case DesignStatus::kInvalid: return 3;
    case DesignStatus::kFailed: return 2;
    case DesignStatus::kOk: return r.stable ? 0 : 1;
  }
  return 3;
}

double or_lowest(const std::optional<double>& x) {
  return x ? *x : -std::numeric_limits<double>::infinity();
}

}  // namespace

const char* to_string(DesignStatus status) {
  static constexpr const char* kNames[] = {"ok", "failed", "invalid"};  // in the enum's order
  return kNames[static_cast<int>(status)];
}

ScreenDesignResult design_margins(const CampbellResult& c) {
  ScreenDesignResult r;
  r.swept = true;
  std::vector<std::string> notes;
  const std::optional<std::string> failure = failure_note(c);
  if (failure) {
    r.status = DesignStatus::kFailed;
    notes.push_back(*failure);
  }
  for (const Crossing& x : c.crossings)
    if (!x.refined) notes.push_back(x.message);

  // Per speed the least damping ratio over the modes, and the least of all. Whether a design
  // is unstable is the sweep's onset: every change of the verdict has a crossing (campbell.h).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double min_ratio = nan, min_speed = nan;
  for (size_t k = 0; k < c.speeds_hz.size(); ++k) {
    double lowest = nan;
    for (const TrackedMode& m : c.modes) {
      const double z = m.damping_ratio[k];
      if (!std::isnan(z) && (std::isnan(lowest) || z < lowest)) lowest = z;
    }
    r.min_damping_curve.push_back(lowest);
    if (!std::isnan(lowest) && (std::isnan(min_ratio) || lowest < min_ratio)) {
      min_ratio = lowest;
      min_speed = c.speeds_hz[k];
    }
  }
  if (c.onset) {
    r.onset_speed_hz = c.onset->speed_hz;
    r.onset_frequency_hz = c.onset->frequency_hz;
    r.onset_mode_id = c.onset->mode_id;
  }
  for (const std::string& n : notes) r.message += (r.message.empty() ? "" : "; ") + n;
  r.onset_below_range = c.onset_below_range;
  r.min_damping_ratio = unless_nan(min_ratio);
  r.min_damping_speed_hz = unless_nan(min_speed);
  r.stable = !failure && !r.onset_speed_hz;
  r.speeds_hz = c.speeds_hz;
  return r;
}

bool ranks_before(const ScreenDesign& a, const ScreenDesign& b) {
  const int ca = rank_class(a.result), cb = rank_class(b.result);
  if (ca != cb) return ca < cb;
  if (ca == 1) {
    const double sa = or_lowest(a.result.onset_speed_hz), sb = or_lowest(b.result.onset_speed_hz);
    if (sa != sb) return sa > sb;
  }
  if (ca <= 1) {
    const double za = or_lowest(a.result.min_damping_ratio), zb = or_lowest(b.result.min_damping_ratio);
    if (za != zb) return za > zb;
  }
  return a.index < b.index;
}

std::vector<std::size_t> rank_designs(const std::vector<ScreenDesign>& designs) {
  std::vector<std::size_t> order(designs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return ranks_before(designs[i], designs[j]); });
  return order;
}

}  // namespace whirl
