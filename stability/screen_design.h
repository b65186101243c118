// The stability margin of one design of a lobe screen (docs/design.md §4.10, docs/screening.md):
// what a Campbell sweep says of it, and the order of designs, best first.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "stability/campbell.h"

namespace whirl {

// kFailed: numerical (film closed, equilibrium or eigen-solution failed at some speed);
// kInvalid: the case reader or the builders rejected the design.
enum class DesignStatus { kOk, kFailed, kInvalid };
const char* to_string(DesignStatus status);  // "ok", "failed", "invalid"

struct ScreenDesignResult {
  DesignStatus status = DesignStatus::kOk;
  std::string message;  // why it failed, or notes (unrefined crossings)
  bool stable = false;  // ok and no onset in the speed range
  // The sweep's onset (every change of its verdict has a crossing, campbell.h).
  std::optional<double> onset_speed_hz;
  // Over all modes and speeds.
  std::optional<double> min_damping_ratio, min_damping_speed_hz;
  // From here on, only for a design whose sweep ran (swept).
  bool swept = false;
  std::optional<double> onset_frequency_hz;
  std::optional<int> onset_mode_id;
  bool onset_below_range = false;
  std::vector<double> speeds_hz;
  std::vector<double> min_damping_curve;  // per speed the least over the modes; NaN: none
  double wall_time_s = 0.0;
};

// The margins of a finished sweep; status kFailed where a speed failed.
ScreenDesignResult design_margins(const CampbellResult& campbell);

// A design point: its index in the grid, its --set overrides and its result.
struct ScreenDesign {
  std::size_t index = 0;
  std::vector<std::string> overrides;
  ScreenDesignResult result;
};

// true when a ranks before b: stable over the whole range first (larger minimum damping
// ratio first), then unstable designs by the highest onset speed and then the larger
// minimum damping ratio; failed and then invalid designs last. Ties: the lower index.
bool ranks_before(const ScreenDesign& a, const ScreenDesign& b);

// Positions into designs, best first.
std::vector<std::size_t> rank_designs(const std::vector<ScreenDesign>& designs);

}  // namespace whirl
