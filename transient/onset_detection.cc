// Whirl onsets from spectrograms, orbits from recordings; see onset_detection.h.
#include "transient/onset_detection.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace whirl {

const char* to_string(WhirlEventKind kind) {
  switch (kind) {
    case WhirlEventKind::kOnset: return "onset";
    case WhirlEventKind::kFrequencyChange: return "frequency_change";
    case WhirlEventKind::kVanish: return "vanish";
  }
  return "?";
}

std::vector<SubsynchronousPeak> subsynchronous_peaks(const Spectrogram& s, const OnsetOptions& o) {
  std::vector<SubsynchronousPeak> peaks(s.times.size());
  const int bins = static_cast<int>(s.frequencies_hz.size());
  for (std::size_t j = 0; j < peaks.size(); ++j) {
    const double limit = std::min(o.sync_fraction * s.speeds_hz[j],
                                  s.speeds_hz[j] - o.sync_guard_bins * s.resolution_hz);
    const int last = std::min(bins - 1, static_cast<int>(std::ceil(limit / s.resolution_hz)) - 1);
    SubsynchronousPeak& p = peaks[j];
    for (int k = std::max(o.floor_bins, 0); k <= last; ++k)
      if (p.bin < 0 || s.amplitude(j, k) > p.amplitude) {
        p.bin = k;
        p.amplitude = s.amplitude(j, k);
      }
    if (p.bin < 0) continue;
    p.frequency_hz = s.frequencies_hz[p.bin];
    if (p.bin > 0 && p.bin < bins - 1) {  // vertex of the parabola through three bins
      const double a = s.amplitude(j, p.bin - 1), b = p.amplitude, c = s.amplitude(j, p.bin + 1);
      const double den = a - 2.0 * b + c;
      if (den < 0.0) p.frequency_hz += 0.5 * (a - c) / den * s.resolution_hz;
    }
  }
  return peaks;
}

std::vector<WhirlEvent> detect_whirls(const Spectrogram& s, const OnsetOptions& o) {
  if (!(o.threshold > 0.0))
    throw std::invalid_argument(fmt::format("onset threshold = {}; expected > 0", o.threshold));
  if (o.min_windows < 1)
    throw std::invalid_argument(fmt::format("onset min_windows = {}; expected >= 1", o.min_windows));
  const auto peaks = subsynchronous_peaks(s, o);
  const int n = static_cast<int>(peaks.size());
  auto active = [&](int j) { return j < n && peaks[j].bin >= 0 && peaks[j].amplitude > o.threshold; };
  // True when windows j .. j + min_windows - 1 all satisfy pred (the data ends count as not).
  auto run = [&](int j, auto pred) {
    for (int i = j; i < j + o.min_windows; ++i)
      if (i >= n || !pred(i)) return false;
    return true;
  };
  auto jumped = [&](double from, double to) {
    const double d = std::abs(to - from);
    return d > o.jump_fraction * from && d > o.jump_bins * s.resolution_hz;
  };

  std::vector<WhirlEvent> events;
  auto emit = [&](WhirlEventKind kind, int j) {
    events.push_back({kind, s.speeds_hz[j], s.times[j], peaks[j].frequency_hz, peaks[j].amplitude, o.channel});
  };
  bool whirling = false;
  double family = 0.0;  // frequency of the current peak family, followed as it drifts
  for (int j = 0; j < n; ++j) {
    if (!whirling) {
      if (run(j, active)) {
        emit(WhirlEventKind::kOnset, j);
        whirling = true;
        family = peaks[j].frequency_hz;
      }
      continue;
    }
    if (run(j, [&](int i) { return !active(i); })) {
      emit(WhirlEventKind::kVanish, j);
      whirling = false;
      continue;
    }
    if (!active(j)) continue;
    const double f = peaks[j].frequency_hz;
    if (!jumped(family, f)) {
      family = f;
    } else if (run(j, [&](int i) { return active(i) && !jumped(f, peaks[i].frequency_hz); })) {
      emit(WhirlEventKind::kFrequencyChange, j);
      family = f;
    }  // else a single stray window: keep following the old family
  }
  return events;
}

RunupAnalysis analyze_runup(const Recording& recording, const Model& model, double sample_rate) {
  const SpectrogramSpec& spec = model.spec.spectrogram;
  RunupAnalysis a;
  a.channel = spec.channel.empty() ? ModelChannels::default_spectrogram_channel(model) : spec.channel;
  const auto signal = recording.column(a.channel);
  const auto speed = recording.column("speed");
  const double t0 = recording.num_rows() ? recording.value(0, 0) : 0.0;
  a.spectrogram = compute_spectrogram(signal, speed, sample_rate, spec, t0);
  double clearance = 0.0;
  for (const auto& p : model.bearings)
    if (!p.bearing->clearances().empty()) {
      clearance = p.bearing->clearances().front();
      break;
    }
  if (!(clearance > 0.0))
    throw std::invalid_argument("spectrogram.threshold: no bearing has a film clearance to scale it");
  OnsetOptions o;
  o.threshold = spec.threshold * clearance;
  o.channel = a.channel;
  a.events = detect_whirls(a.spectrogram, o);
  GrowthOptions g;
  g.clearance = clearance;
  a.growth = measure_growth(a.spectrogram, subsynchronous_peaks(a.spectrogram, o), g);
  return a;
}

Orbit extract_orbit(const Recording& r, const std::string& channel_y, const std::string& channel_z,
                    double speed_hz, int revolutions) {
  if (!(speed_hz > 0.0) || revolutions < 1)
    throw std::invalid_argument(fmt::format("orbit at {} Hz over {} revolutions; expected a speed > 0 and >= 1 revolution",
                                            speed_hz, revolutions));
  const int iy = r.index(channel_y), iz = r.index(channel_z), is = r.index("speed");
  const std::size_t n = r.num_rows();
  // The first sample at or past speed_hz from the start's side (a run-up's or a run-down's).
  std::size_t centre = n;
  for (std::size_t i = 0; i < n; ++i)
    if ((r.value(i, is) - speed_hz) * (r.value(0, is) - speed_hz) <= 0.0) {
      centre = i;
      break;
    }
  if (centre == n)
    throw std::invalid_argument(fmt::format("orbit at {} Hz: the run-up never reaches this speed", speed_hz));
  const double tc = r.value(centre, 0), half = 0.5 * revolutions / speed_hz;
  Orbit orbit;
  orbit.speed_hz = speed_hz;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = r.value(i, 0);
    if (t < tc - half || t > tc + half) continue;
    orbit.time.push_back(t);
    orbit.y.push_back(r.value(i, iy));
    orbit.z.push_back(r.value(i, iz));
  }
  return orbit;
}

const WhirlEvent* first_onset(const RunupAnalysis& analysis) {
  for (const WhirlEvent& e : analysis.events)
    if (e.kind == WhirlEventKind::kOnset) return &e;
  return nullptr;
}

}  // namespace whirl
