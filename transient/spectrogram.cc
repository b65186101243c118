// STFT spectrogram with FFTW3; see spectrogram.h.
#include "transient/spectrogram.h"

#include <cmath>
#include <fftw3.h>
#include <fmt/format.h>
#include <mutex>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace whirl {
namespace {

// FFTW's planner is not thread-safe; plans are created and destroyed under this lock.
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

// Buffers and the r2c plan of one window length, made once per spectrogram.
class RealFft {
 public:
  explicit RealFft(int n) : n_(n) {
    in_ = fftw_alloc_real(n);
    out_ = fftw_alloc_complex(n / 2 + 1);
    std::lock_guard lock(fftw_planner_mutex());
    plan_ = fftw_plan_dft_r2c_1d(n, in_, out_, FFTW_ESTIMATE);
  }
  ~RealFft() {
    {
      std::lock_guard lock(fftw_planner_mutex());
      fftw_destroy_plan(plan_);
    }
    fftw_free(in_);
    fftw_free(out_);
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  double* input() { return in_; }
  void execute() { fftw_execute(plan_); }
  double magnitude(int k) const { return std::hypot(out_[k][0], out_[k][1]); }

 private:
  int n_;
  double* in_;
  fftw_complex* out_;
  fftw_plan plan_;
};

}  // namespace

Spectrogram compute_spectrogram(std::span<const double> signal, std::span<const double> speed_hz,
                                double sample_rate, const SpectrogramSpec& spec, double start_time) {
  if (!(sample_rate > 0.0))
    throw std::invalid_argument(fmt::format("spectrogram: sample rate = {} Hz; expected > 0", sample_rate));
  if (speed_hz.size() != signal.size())
    throw std::invalid_argument(fmt::format("spectrogram: {} speed samples for {} signal samples; expected equally many",
                                            speed_hz.size(), signal.size()));
  const int n = static_cast<int>(std::lround(spec.window * sample_rate));
  const int hop = static_cast<int>(std::lround(spec.shift * sample_rate));
  if (n < 4)
    throw std::invalid_argument(fmt::format("spectrogram.window = {} s is {} samples at {} Hz; expected >= 4 samples",
                                            spec.window, n, sample_rate));
  if (hop < 1)
    throw std::invalid_argument(fmt::format("spectrogram.shift = {} s; expected >= one sample ({} s)",
                                            spec.shift, 1.0 / sample_rate));
  if (static_cast<std::size_t>(n) > signal.size())
    throw std::invalid_argument(fmt::format("spectrogram.window = {} s; expected <= the recorded {} s",
                                            spec.window, signal.size() / sample_rate));

  // Periodic Hann window; its coherent gain sum(w) = n/2 sets the amplitude scale.
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * i / n));
  const double gain = std::accumulate(w.begin(), w.end(), 0.0);

  const int bins = n / 2 + 1;
  const int windows = static_cast<int>((signal.size() - n) / hop) + 1;
  Spectrogram s;
  s.resolution_hz = sample_rate / n;
  s.frequencies_hz.resize(bins);
  for (int k = 0; k < bins; ++k) s.frequencies_hz[k] = k * s.resolution_hz;
  s.times.resize(windows);
  s.speeds_hz.resize(windows);
  s.amplitude.resize(windows, bins);

  RealFft fft(n);
  for (int j = 0; j < windows; ++j) {
    const std::size_t first = static_cast<std::size_t>(j) * hop;
    const auto seg = signal.subspan(first, n);
    // The window's least-squares line removed, not only its mean: on a ramp the static
    // position drifts, and a drift's Hann leakage masked the seeded whirl below ~3e-4 c.
    const double mid = 0.5 * (n - 1);
    double mean = 0.0, trend = 0.0;
    for (int i = 0; i < n; ++i) {
      mean += seg[i];
      trend += (i - mid) * seg[i];
    }
    mean /= n;
    trend *= 12.0 / (static_cast<double>(n) * (static_cast<double>(n) * n - 1.0));
    for (int i = 0; i < n; ++i) fft.input()[i] = (seg[i] - mean - trend * (i - mid)) * w[i];
    fft.execute();
    for (int k = 0; k < bins; ++k) {
      const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);  // bins without a mirror image
      s.amplitude(j, k) = (edge ? 1.0 : 2.0) * fft.magnitude(k) / gain;
    }
    s.times[j] = start_time + (first + 0.5 * (n - 1)) / sample_rate;
    const auto sp = speed_hz.subspan(first, n);
    s.speeds_hz[j] = std::accumulate(sp.begin(), sp.end(), 0.0) / n;
  }
  return s;
}

}  // namespace whirl
