// Campbell sweep: modal solutions over a list of speeds (in parallel), tracked modes, and the
// speeds where a tracked mode starts or stops growing (onset of instability and
// re-stabilisation), each refined by bisection on the speed with re-linearization; where the
// verdict (some mode grows) changes between two speeds and no tracked mode pairs across, the
// bisection runs on the spectral abscissa instead (docs/design.md §4.7).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stability/linear_system.h"
#include "stability/modal_solver.h"
#include "stability/mode_tracking.h"

namespace whirl {

enum class CrossingDirection { kToUnstable, kToStable };
const char* to_string(CrossingDirection d);  // "unstable" | "stable"

struct Crossing {
  double speed_hz = 0.0;
  double frequency_hz = 0.0;  // of the crossing mode at speed_hz
  int mode_id = -1;
  CrossingDirection to = CrossingDirection::kToUnstable;
  // false: the refinement stopped early (message says why) and speed_hz interpolates the
  // last bracket linearly in the real part.
  bool refined = true;
  std::string message;
  // true: the mode entered the reported set already unstable at speed_hz while another mode
  // was unstable before it (no bracket to refine; the verdict did not change).
  bool appeared = false;
  // true: refined by bisection on the spectral abscissa (the largest growth margin over the
  // reported modes, modal_solver.h) because no tracked mode pairs across the bracket where
  // the verdict changes; mode_id is then the most growing mode at the unstable grid speed.
  bool on_abscissa = false;
  ModeLabel label = ModeLabel::kNone;  // of the crossing mode at speed_hz
};

struct SpeedStatus {
  bool ok = true;
  std::string message;  // names the speed and what failed
};

struct CampbellOptions {
  std::vector<double> speeds_hz;  // increasing
  ModalOptions modal;
  TrackingOptions tracking;
  // Worker threads, each sweeping a contiguous chunk of the speeds in increasing order with its
  // own linearizer: results depend on it only as far as a linearizer's warm start from its
  // previous speed changes the operating point (within the equilibrium tolerance).
  int threads = 1;
  double speed_tolerance = 1e-8;     // relative width of the final bisection bracket
  // Called as (speeds done, total) after each speed, serialized, from the worker threads.
  std::function<void(int, int)> progress;
};

// One tracked mode across the sweep; NaN (and Whirl::kNone) where it is absent.
struct TrackedMode {
  int id = 0;
  std::vector<double> frequency_hz, real_part, damping_ratio, log_decrement;
  std::vector<Whirl> whirl;
  std::vector<ModeLabel> label;  // kNone where absent or not told
};

// The label a tracked mode has at most speeds where it has one (kNone if it never has one);
// ties go to the label seen first.
ModeLabel dominant_label(const TrackedMode& mode);

struct CampbellResult {
  std::vector<double> speeds_hz;
  std::vector<SpeedStatus> status;   // per speed
  std::vector<ModalResult> modal;    // per speed (empty modes where status failed)
  std::vector<TrackedMode> modes;    // by id
  // First crossing to unstable; also set (refined = false, at the first speed) when a mode
  // is already unstable at the first speed, with onset_below_range = true.
  std::optional<Crossing> onset;
  bool onset_below_range = false;
  std::vector<Crossing> crossings;   // all, by speed
  bool ok() const;                   // every speed succeeded, every bracketed crossing refined
};

// The linearized system at one speed. run_campbell calls each one from one thread only, at
// increasing speeds within its chunk of the sweep (and at the bisection speeds of one
// crossing), so it may keep state from call to call, e.g. the last operating point to warm
// start from.
using Linearizer = std::function<LinearSystem(double speed_hz)>;
// Makes a fresh Linearizer; called once per worker thread and per refined crossing.
using LinearizerFactory = std::function<Linearizer()>;

// Exceptions a linearizer throws at a speed are reported in status[k] with the speed; the
// other speeds are kept.
CampbellResult run_campbell(const LinearizerFactory& make_linearizer, const CampbellOptions& options);
// The same with one stateless linearize for all threads (callable from several at once).
CampbellResult run_campbell(const Linearizer& linearize, const CampbellOptions& options);

}  // namespace whirl
