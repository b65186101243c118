// The linearizers a Campbell sweep runs on, about the operating point a case asks for
// ([campbell] linearize_about): the static equilibrium, or the paper's "transient steady
// state" obtained from the run-up integrator (docs/design.md §1, §4.5). It lives in transient/
// because the second needs the integrator; the first is stability/'s EquilibriumLinearizer.
#pragma once

#include <stdexcept>
#include <string>

#include "io/case_spec.h"
#include "model/model.h"
#include "stability/campbell.h"
#include "stability/operating_point.h"
#include "transient/runup.h"

namespace whirl {

struct SteadyStateLinearizerOptions {
  OperatingPoint about = OperatingPoint::kEquilibrium;
  double settle_time = 0.5;  // s at constant speed before the transient steady state
  OperatingPointOptions operating_point;  // equilibrium and finite differences
};

// about, settle_time and the penalty stiffness of a case's [campbell] section.
SteadyStateLinearizerOptions linearizer_options(const CampbellSpec& campbell);

// The transient steady state at one speed: from `start`, integrated at constant speed for
// settle_time; state is the final one. status and message are the run-up's.
struct SteadyStateResult {
  RunupStatus status = RunupStatus::kCompleted;
  std::string message;
  ModelState state;
};

SteadyStateResult transient_steady_state(const Model& model, double speed_hz,
                                         const ModelState& start, double settle_time);

// A transient steady state that did not complete; the message names the speed.
class SteadyStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Each linearizer it makes warm starts its equilibria from its previous speed
// (EquilibriumLinearizer); about the transient steady state, it throws SteadyStateError
// where the settling fails (run_campbell reports it as that speed's failure).
LinearizerFactory make_linearizer(const Model& model, const SteadyStateLinearizerOptions& options);

}  // namespace whirl
