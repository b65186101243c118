// A screen of designs: each a set of overrides on the case, swept by its Campbell speeds,
// ranked by stability margin (stable first, then by onset speed; docs/design.md §4.10).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct ScreenRequest {
  std::vector<std::vector<std::string>> designs;  // per design its "KEY=VALUE" overrides
  int threads = 1;  // designs evaluated in parallel, one thread each
};

struct ScreenDesignValue {
  std::vector<std::string> overrides;
  std::string status, message;  // status "ok", "failed" or "invalid" (the overrides refused)
  bool stable = false;          // ok and no onset in the speed range
  std::optional<double> onset_speed_hz, min_damping_ratio, min_damping_speed_hz;
};

struct ScreenReport {
  std::vector<ScreenDesignValue> designs;  // in the order asked
  std::vector<std::size_t> ranking;        // design indices, best first
  std::string json;  // {"case", "designs": [{index, overrides, ...the CLI's design keys}], "ranking"}
  std::string to_json() const { return json; }
};

// Each design's case is the case's file read with the case's overrides, then the design's.
// A design's own failure is in its status; throws InputError for threads < 1.
ScreenReport screen(const Case& c, const ScreenRequest& request);

}  // namespace whirl
