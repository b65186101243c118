// Short-time Fourier transform of a recorded channel (paper Sec. 2.5, docs/design.md §4.9):
// Hann window of SpectrogramSpec::window seconds shifted by SpectrogramSpec::shift, the
// window's least-squares line removed, single-sided amplitude per frequency bin scaled so that a sine of
// amplitude A shows a peak of A. Per window also its mid time and mean shaft speed.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "io/case_spec.h"

namespace whirl {

struct Spectrogram {
  std::vector<double> frequencies_hz;  // bin k at k / window_length
  std::vector<double> times;           // mid time of each window, s
  std::vector<double> speeds_hz;       // mean shaft speed in each window
  Eigen::MatrixXd amplitude;           // (windows x bins), unit of the signal
  double resolution_hz = 0.0;          // 1 / window length (bin spacing)
};

// signal and speed_hz sampled at sample_rate, starting at start_time. Throws
// std::invalid_argument when the window does not fit into the signal or the sizes differ.
Spectrogram compute_spectrogram(std::span<const double> signal, std::span<const double> speed_hz,
                                double sample_rate, const SpectrogramSpec& spec,
                                double start_time = 0.0);

}  // namespace whirl
