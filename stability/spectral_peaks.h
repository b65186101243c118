// The strongest frequencies of a sampled motion: the evidence of a quasi-periodic one (two
// incommensurate frequencies) next to its Poincaré returns (stability/poincare_returns.h).
#pragma once

#include <vector>

namespace whirl {

struct MotionFrequencies {
  double strongest_hz = 0.0;
  // The strongest peak that is no harmonic of the first (farther than harmonic_tolerance
  // bins, times the multiple, from every multiple of it: the Hann window's side lobes lie
  // within 4 bins) and above floor x the first's amplitude; 0 when there is none.
  double second_hz = 0.0;
  double resolution_hz = 0.0;  // 1 / the record's length
};

// x sampled at equal spacing dt: its mean removed, a Hann window, the amplitude spectrum's
// local maxima located by a parabola through the log amplitudes of three bins.
MotionFrequencies motion_frequencies(const std::vector<double>& x, double dt, double harmonic_tolerance = 4.0,
                                     double floor = 0.01);

}  // namespace whirl
