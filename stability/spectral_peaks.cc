// The strongest frequencies of a sampled motion; see spectral_peaks.h.
#include "stability/spectral_peaks.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

namespace whirl {
namespace {

// |X_k| of the Hann-windowed x without its mean, k = 0 .. n / 2 (a direct transform: the
// records are a few thousand samples, called once per speed).
std::vector<double> amplitude_spectrum(const std::vector<double>& x) {
  const std::size_t n = x.size();
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n);
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = (x[i] - mean) * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n)));
  std::vector<double> a(n / 2 + 1);
  for (std::size_t k = 0; k < a.size(); ++k) {
    std::complex<double> sum = 0.0;
    const std::complex<double> step = std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n));
    std::complex<double> phase = 1.0;
    for (std::size_t i = 0; i < n; ++i, phase *= step) sum += w[i] * phase;
    a[k] = std::abs(sum);
  }
  return a;
}

struct Peak {
  double bin = 0.0, amplitude = 0.0;
};

std::vector<Peak> peaks_by_amplitude(const std::vector<double>& a) {
  std::vector<Peak> peaks;
  for (std::size_t k = 1; k + 1 < a.size(); ++k) {
    if (!(a[k] > a[k - 1] && a[k] >= a[k + 1])) continue;
    const double l = std::log(std::max(a[k - 1], 1e-300)), c = std::log(a[k]), r = std::log(std::max(a[k + 1], 1e-300));
    const double curvature = l - 2.0 * c + r;
    const double offset = curvature < 0.0 ? std::clamp(0.5 * (l - r) / curvature, -0.5, 0.5) : 0.0;
    peaks.push_back({static_cast<double>(k) + offset, a[k]});
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& p, const Peak& q) { return p.amplitude > q.amplitude; });
  return peaks;
}

}  // namespace

MotionFrequencies motion_frequencies(const std::vector<double>& x, double dt, double harmonic_tolerance, double floor) {
  MotionFrequencies f;
  if (x.size() < 8 || !(dt > 0.0)) return f;
  f.resolution_hz = 1.0 / (static_cast<double>(x.size()) * dt);
  const std::vector<Peak> peaks = peaks_by_amplitude(amplitude_spectrum(x));
  if (peaks.empty()) return f;
  const double first = peaks.front().bin;
  f.strongest_hz = first * f.resolution_hz;
  for (const Peak& p : peaks) {
    if (p.amplitude < floor * peaks.front().amplitude) break;
    const double multiple = std::max(1.0, std::round(p.bin / first));
    if (std::abs(p.bin - multiple * first) > harmonic_tolerance * multiple) {
      f.second_hz = p.bin * f.resolution_hz;
      break;
    }
  }
  return f;
}

}  // namespace whirl
