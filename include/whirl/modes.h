// The eigenvalues of the linearized system at one running speed.
#pragma once

#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct ModeValue {
  double frequency_hz = 0.0, real_part = 0.0, damping_ratio = 0.0;
  double log_decrement = 0.0;  // +-inf for an overdamped mode (null in JSON)
  std::string whirl, label;
};

struct ModesAtSpeed {
  std::string case_name;
  double speed_hz = 0.0;
  std::vector<ModeValue> modes;
  bool stable = false;
  bool ok = false;        // the eigen-solution converged
  std::string status, message;
  std::string method;     // "dense" or "sparse"
  std::string to_json(int indent = 2) const;  // `whirl modes --json`
};

// Throws InputError unless speed_hz > 0; an eigen-solution failure is in ok/message.
ModesAtSpeed modes(const Case& c, double speed_hz);

}  // namespace whirl
