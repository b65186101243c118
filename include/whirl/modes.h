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
  // Films of the operating point at the contact limit (eps > 0.99 when circular, where
  // `bearing` fails with eccentricity_limit): the verdict above holds for the linearized
  // model, which is outside the film model's validity there. One line per film.
  std::vector<std::string> near_contact;
  std::string to_json(int indent = 2) const;  // `whirl modes --json`
};

// Throws InputError unless speed_hz > 0; an eigen-solution failure is in ok/message.
ModesAtSpeed modes(const Case& c, double speed_hz);

}  // namespace whirl
