// Whirl growth rates from the tracked subsynchronous peak; see whirl_growth.h.
#include "transient/whirl_growth.h"

#include "transient/onset_detection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace whirl {
namespace {

// The median peak of the windows before the first one at or above the ceiling.
double median_amplitude(const std::vector<SubsynchronousPeak>& peaks, double ceiling) {
  std::vector<double> a;
  for (const auto& p : peaks) {
    if (p.bin >= 0 && p.amplitude >= ceiling) break;
    if (p.bin >= 0 && p.amplitude > 0.0) a.push_back(p.amplitude);
  }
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

// The whirl's amplitude in window j: the power of the peak's Hann main lobe (+-2 bins),
// scaled so that a sine on a bin centre gives its amplitude. The peak bin alone scallops by
// up to 15 % as the whirl's frequency drifts across the bins, which biases d ln A / dt by
// about 1/s on the unit test's ramp.
double lobe_amplitude(const Spectrogram& s, int j, int peak) {
  const int bins = static_cast<int>(s.amplitude.cols());
  double power = 0.0;
  for (int k = std::max(peak - 2, 0); k <= std::min(peak + 2, bins - 1); ++k) power += s.amplitude(j, k) * s.amplitude(j, k);
  return std::sqrt(power / 1.5);  // Hann on a bin centre: 1 + 2 x 0.5^2
}

// The onset of s = a (speed - onset) from ln A itself, without differentiating it:
// ln A(t) = c + a (Phi(t) - onset t) with Phi the integral of the speed, a linear least-squares
// fit of ln A on (1, Phi, t) over the windows [first, last), for any speed profile.
void fit_onset(const Spectrogram& s, const std::vector<double>& ln_a, int first, int last, WhirlGrowth& g) {
  const int n = last - first;
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd log_a(n);
  double phi = 0.0;
  for (int j = first; j < last; ++j) {
    if (j > first) phi += 0.5 * (s.speeds_hz[j] + s.speeds_hz[j - 1]) * (s.times[j] - s.times[j - 1]);
    const double t = s.times[j] - s.times[first];
    design.row(j - first) << 1.0, phi, t;
    log_a(j - first) = ln_a[j - first];
  }
  const Eigen::Vector3d c = design.colPivHouseholderQr().solve(log_a);
  g.rate_slope = c(1);
  if (c(1) > 0.0 && std::isfinite(c(1)) && std::isfinite(c(2))) g.onset_speed_hz = -c(2) / c(1);
}

// On a rising speed the linear growth rate rises with the speed; a whirl that saturates in
// a small limit cycle before the ceiling (a supercritical onset) shows a rate that falls
// again. The linear windows end half a slope width after the largest centred rate, also
// when that is the last one (windows that have no centred rate of their own and lie
// beyond it are left out: on the Laval cases' 0.022 s shift, the band's last window).
int unsaturated_end(const Spectrogram& s, const std::vector<GrowthSample>& samples, int first, int last,
                    double half_width) {
  if (samples.empty() || !(s.speeds_hz[last - 1] > s.speeds_hz[first])) return last;
  const auto peak = std::max_element(samples.begin(), samples.end(), [](const auto& a, const auto& b) {
    return a.rate_per_s < b.rate_per_s;
  });
  int end = first;
  while (end < last && s.times[end] <= peak->time_s + half_width + 1e-12) ++end;
  return end;
}

bool within(double x, double a, double b) { return x >= std::min(a, b) && x <= std::max(a, b); }

}  // namespace

WhirlGrowth measure_growth(const Spectrogram& s, const std::vector<SubsynchronousPeak>& peaks,
                           const GrowthOptions& o) {
  if (!(o.clearance > 0.0) || !(o.ceiling > 0.0) || !(o.floor_factor > 1.0))
    throw std::invalid_argument(fmt::format("whirl growth: clearance {} m, ceiling {}, floor factor {}; expected "
                                            "> 0, > 0 and > 1", o.clearance, o.ceiling, o.floor_factor));
  WhirlGrowth g;
  g.ceiling = o.ceiling * o.clearance;
  g.seed_level = median_amplitude(peaks, g.ceiling);
  g.floor = o.floor_factor * g.seed_level;
  if (peaks.empty() || !(g.floor < g.ceiling)) return g;
  const auto [first, last] = growth_windows(peaks, g.floor, g.ceiling);
  if (last - first < o.min_windows) return g;
  std::vector<double> ln_a;  // ln A of the windows [first, last)
  for (int j = first; j < last; ++j) ln_a.push_back(std::log(lobe_amplitude(s, j, peaks[j].bin)));
  // Centred slopes only: a one-sided one at the band's edges mixes in the seed's plateau.
  const double margin = o.slope_half_width - 1e-9;
  for (int j = first; j < last; ++j) {
    if (s.times[j] - s.times[first] < margin || s.times[last - 1] - s.times[j] < margin) continue;
    std::vector<double> t, log_a;
    for (int i = first; i < last; ++i)
      if (std::abs(s.times[i] - s.times[j]) <= o.slope_half_width + 1e-12) {
        t.push_back(s.times[i]);
        log_a.push_back(ln_a[i - first]);
      }
    if (t.size() < 3) continue;
    g.samples.push_back({s.times[j], s.speeds_hz[j], peaks[j].frequency_hz, lobe_amplitude(s, j, peaks[j].bin),
                         slope(t, log_a)});
  }
  const int end = unsaturated_end(s, g.samples, first, last, o.slope_half_width);
  if (end - first < o.min_windows) {
    g.samples.clear();
    return g;
  }
  std::erase_if(g.samples, [&](const GrowthSample& x) { return x.time_s > s.times[end - 1]; });
  fit_onset(s, ln_a, first, end, g);
  // The onset precedes the growth it explains: a zero after the first growth window or
  // before the run's first window is an extrapolation the windows do not support.
  if (g.onset_speed_hz && !within(*g.onset_speed_hz, s.speeds_hz.front(), s.speeds_hz[first]))
    g.onset_speed_hz.reset();
  return g;
}

}  // namespace whirl
