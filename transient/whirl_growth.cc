// Whirl growth rates from the tracked subsynchronous peak; see whirl_growth.h.
#include "transient/whirl_growth.h"

#include "transient/onset_detection.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace whirl {
namespace {

double median_amplitude(const std::vector<SubsynchronousPeak>& peaks) {
  std::vector<double> a;
  for (const auto& p : peaks)
    if (p.bin >= 0 && p.amplitude > 0.0) a.push_back(p.amplitude);
  if (a.empty()) return 0.0;
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return a[a.size() / 2];
}

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The windows [first, last) of the linear growth: ending before the first window at or
// above the ceiling (else at the largest peak), starting after the last one at or below
// the floor before it.
std::pair<int, int> growth_windows(const std::vector<SubsynchronousPeak>& peaks, double floor, double ceiling) {
  const int n = static_cast<int>(peaks.size());
  const auto amplitude = [&](int j) { return peaks[j].bin >= 0 ? peaks[j].amplitude : 0.0; };
  int last = 0;
  while (last < n && amplitude(last) < ceiling) ++last;
  if (last == n) last = static_cast<int>(std::max_element(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) {
                          return a.amplitude < b.amplitude;
                        }) - peaks.begin()) + 1;
  int first = last;
  while (first > 0 && amplitude(first - 1) > floor && amplitude(first - 1) < ceiling) --first;
  return {first, last};
}

}  // namespace

WhirlGrowth measure_growth(const Spectrogram& s, const std::vector<SubsynchronousPeak>& peaks,
                           const GrowthOptions& o) {
  if (!(o.clearance > 0.0) || !(o.ceiling > 0.0) || !(o.floor_factor > 1.0))
    throw std::invalid_argument(fmt::format("whirl growth: clearance {} m, ceiling {}, floor factor {}; expected "
                                            "> 0, > 0 and > 1", o.clearance, o.ceiling, o.floor_factor));
  WhirlGrowth g;
  g.seed_level = median_amplitude(peaks);
  g.floor = o.floor_factor * g.seed_level;
  g.ceiling = o.ceiling * o.clearance;
  if (peaks.empty() || !(g.floor < g.ceiling)) return g;
  const auto [first, last] = growth_windows(peaks, g.floor, g.ceiling);
  if (last - first < o.min_windows) return g;
  for (int j = first; j < last; ++j) {
    std::vector<double> t, log_a;
    for (int i = first; i < last; ++i)
      if (std::abs(s.times[i] - s.times[j]) <= o.slope_half_width + 1e-12) {
        t.push_back(s.times[i]);
        log_a.push_back(std::log(peaks[i].amplitude));
      }
    if (t.size() < 3) continue;
    g.samples.push_back({s.times[j], s.speeds_hz[j], peaks[j].frequency_hz, peaks[j].amplitude, slope(t, log_a)});
  }
  if (g.samples.size() < 2) return g;
  std::vector<double> speed, rate;
  for (const auto& x : g.samples) {
    speed.push_back(x.speed_hz);
    rate.push_back(x.rate_per_s);
  }
  g.rate_slope = slope(speed, rate);
  if (!(g.rate_slope > 0.0) || !std::isfinite(g.rate_slope)) return g;
  double mean_speed = 0, mean_rate = 0;
  for (std::size_t i = 0; i < speed.size(); ++i) {
    mean_speed += speed[i] / speed.size();
    mean_rate += rate[i] / rate.size();
  }
  g.onset_speed_hz = mean_speed - mean_rate / g.rate_slope;
  return g;
}

}  // namespace whirl
