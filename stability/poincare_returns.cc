// Poincaré returns and the quasi-periodic test; see poincare_returns.h.
#include "stability/poincare_returns.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace whirl {
namespace {

double mean_step(const std::vector<double>& p, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i + 1 < to; ++i) sum += std::abs(p[i + 1] - p[i]);
  return to > from + 1 ? sum / static_cast<double>(to - from - 1) : 0.0;
}

}  // namespace

PoincareReturns poincare_returns(const std::vector<double>& q, const std::vector<double>& v, double dt) {
  PoincareReturns r;
  for (std::size_t i = 0; i + 1 < q.size() && i + 1 < v.size(); ++i) {
    const double v0 = v[i], v1 = v[i + 1];
    if (!(v0 > 0.0 && v1 <= 0.0)) continue;
    const double a = v0 / (v0 - v1);
    r.times.push_back((static_cast<double>(i) + a) * dt);
    r.positions.push_back((1 - a) * q[i] + a * q[i + 1]);
    r.last_sample = static_cast<int>(i);
  }
  return r;
}

ReturnsVerdict classify_returns(const std::vector<double>& positions, double amplitude,
                                const QuasiPeriodicCriteria& criteria) {
  ReturnsVerdict v;
  const std::size_t n = positions.size();
  if (n < 2 || !(amplitude > 0.0)) {
    v.evidence = fmt::format("{} Poincaré returns: too few to tell", n);
    return v;
  }
  const auto [lo, hi] = std::minmax_element(positions.begin(), positions.end());
  const double range = *hi - *lo;
  v.spread = range / amplitude;
  std::vector<double> sorted = positions;
  std::sort(sorted.begin(), sorted.end());
  v.distinct_values = 1;
  for (std::size_t i = 1; i < n; ++i)
    if (sorted[i] - sorted[i - 1] > criteria.cluster_tolerance * range) ++v.distinct_values;
  const double early = mean_step(positions, 0, n / 2), late = mean_step(positions, n / 2, n);
  v.step_ratio = early > 0.0 ? late / early : 0.0;
  v.quasi_periodic = static_cast<int>(n) >= criteria.min_returns && v.spread > criteria.min_spread &&
                     2 * v.distinct_values > static_cast<int>(n) && v.step_ratio >= criteria.min_step_ratio;
  v.evidence = fmt::format(
      "{} Poincaré returns spread over {:.3g} of the amplitude in {} distinct values, steps between returns "
      "{} (late/early {:.3g})",
      n, v.spread, v.distinct_values, v.step_ratio >= criteria.min_step_ratio ? "not shrinking" : "shrinking",
      v.step_ratio);
  return v;
}

}  // namespace whirl
