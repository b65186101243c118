// Subsynchronous whirls in a run-up (docs/design.md §4.9): per spectrogram window the largest
// peak below sync_fraction x running speed (and clear of the synchronous line's window
// leakage, and above a floor of a few bins); a whirl is
// present while that peak exceeds a threshold for at least min_windows consecutive
// windows. Events: a whirl appears (onset), changes frequency abruptly (a new peak
// family: a bifurcation), or vanishes. Orbits: the samples over N revolutions around a
// given shaft speed.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "transient/recorder.h"
#include "transient/spectrogram.h"
#include "transient/whirl_growth.h"

namespace whirl {

struct OnsetOptions {
  double threshold = 0.0;       // peak amplitude that counts as a whirl, unit of the signal
  double sync_fraction = 0.95;  // search below this fraction of the running speed ...
  // ... and at least this many bins below it: the Hann main lobe of the synchronous line is
  // +-2 bins wide, which at low speeds reaches below 0.95 x running speed.
  int sync_guard_bins = 3;
  int floor_bins = 2;           // ignore bins below this (mean drift, window leakage)
  int min_windows = 2;          // consecutive windows that confirm a change of state
  // A new peak family: the frequency moves by more than this fraction (and by more than
  // jump_bins bins) from one window to the next and stays there.
  double jump_fraction = 0.1;
  int jump_bins = 3;
  std::string channel;  // copied into the events
};

struct SubsynchronousPeak {
  double frequency_hz = 0.0;  // refined by a parabola through the peak bin and its neighbours
  double amplitude = 0.0;
  int bin = -1;               // -1 when the window has no bin in the search band
};

enum class WhirlEventKind { kOnset, kFrequencyChange, kVanish };

struct WhirlEvent {
  WhirlEventKind kind = WhirlEventKind::kOnset;
  double speed_hz = 0.0;  // mean shaft speed of the window
  double time_s = 0.0;    // mid time of the window
  double frequency_hz = 0.0;
  double amplitude = 0.0;
  std::string channel;
};

const char* to_string(WhirlEventKind kind);  // "onset", "frequency_change", "vanish"

std::vector<SubsynchronousPeak> subsynchronous_peaks(const Spectrogram& s, const OnsetOptions& o);
std::vector<WhirlEvent> detect_whirls(const Spectrogram& s, const OnsetOptions& o);

// Spectrogram, whirl events and whirl growth (whirl_growth.h) of one run-up per the case's
// [spectrogram] section: the channel (default: the first bearing's journal y), threshold x
// the first film clearance of the first bearing. Throws std::invalid_argument for an
// unknown channel or too short a recording.
struct RunupAnalysis {
  std::string channel;
  Spectrogram spectrogram;
  std::vector<WhirlEvent> events;
  WhirlGrowth growth;
};
RunupAnalysis analyze_runup(const Recording& recording, const Model& model, double sample_rate);

// The first whirl onset event of an analysis, if any.
const WhirlEvent* first_onset(const RunupAnalysis& analysis);

struct Orbit {
  double speed_hz = 0.0;
  std::vector<double> time, y, z;
};
// The samples of (channel_y, channel_z) over `revolutions` shaft revolutions centred on
// the first time the shaft reaches speed_hz. Throws std::invalid_argument when the speed
// is never reached or a channel is missing.
Orbit extract_orbit(const Recording& recording, const std::string& channel_y,
                    const std::string& channel_z, double speed_hz, int revolutions);

}  // namespace whirl
