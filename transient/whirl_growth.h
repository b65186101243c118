// Growth of the subsynchronous whirl in a run-up (docs/design.md §4.10): the envelope is the
// tracked subsynchronous spectrogram peak (onset_detection.h), its main lobe's power; for a whirl x = A e^{s t}
// cos(w t), a window's transform is e^{s t_mid} times a constant, so d ln A / dt of the
// peak is the growth rate s exactly while s and w change slowly. It is taken where the
// growth is linear: above floor_factor x the seed level (the median peak before the whirl
// first passes the ceiling, which the seeding perturbation sets) and below ceiling x the film
// clearance, before the whirl first passes the ceiling, and on a rising speed up to half a
// slope width after the largest rate (a whirl that saturates below the ceiling). The rate
// line's zero is that of s = a (speed - onset) fitted to those windows through ln A itself:
// ln A = c + a (integral of speed dt - onset t), linear in (c, a, a onset); verify takes its
// lag-free onset along the damping map instead where it has Re lambda at the rates
// (verify_onsets.h).
#pragma once

#include <optional>
#include <vector>

#include "transient/spectrogram.h"

namespace whirl {

struct SubsynchronousPeak;  // onset_detection.h

struct GrowthOptions {
  double clearance = 0.0;      // m, the film clearance the ceiling is a fraction of
  double floor_factor = 20.0;  // lower bound: this many times the seed level
  double ceiling = 0.1;        // upper bound: this fraction of the clearance
  // Half-width of the least-squares slope of ln A, s; about half a spectrogram window.
  double slope_half_width = 0.05;
  int min_windows = 3;         // fewer linear-growth windows: no growth measured
};

struct GrowthSample {
  double time_s = 0.0, speed_hz = 0.0, frequency_hz = 0.0;
  double amplitude = 0.0;    // unit of the signal
  double rate_per_s = 0.0;   // d ln A / dt
};

struct WhirlGrowth {
  double seed_level = 0.0;  // median subsynchronous peak of the run
  double floor = 0.0, ceiling = 0.0;  // the linear-growth band, unit of the signal
  std::vector<GrowthSample> samples;  // the linear-growth windows, in time order
  // Zero of the fitted rate = a (speed - onset); absent without enough windows, with a
  // slope a <= 0, or outside the speeds from the run's first window to the first growth one.
  std::optional<double> onset_speed_hz;
  double rate_slope = 0.0;  // a, 1/s per Hz
};

// Throws std::invalid_argument for a clearance or band that is not positive.
WhirlGrowth measure_growth(const Spectrogram& s, const std::vector<SubsynchronousPeak>& peaks,
                           const GrowthOptions& o);

}  // namespace whirl
