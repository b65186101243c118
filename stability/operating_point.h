// The LinearSystem about the static equilibrium at one speed: linearize_at_equilibrium() from
// the rest state (safe to call from several threads at once: a workspace per call), and
// EquilibriumLinearizer, the run_campbell linearizer for campbell.linearize_about =
// "equilibrium", which warm starts each equilibrium from the one it solved last.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "model/model.h"
#include "stability/equilibrium.h"
#include "stability/linear_system.h"
#include "stability/linearize.h"

namespace whirl {

// Numerical failure of the equilibrium; the message names the speed and what failed.
class EquilibriumError : public std::runtime_error {
 public:
  EquilibriumError(const std::string& what, double speed_hz)
      : std::runtime_error(what), speed_hz_(speed_hz) {}
  double speed_hz() const { return speed_hz_; }

 private:
  double speed_hz_;
};

struct OperatingPointOptions {
  EquilibriumOptions equilibrium;
  LinearizeOptions linearize;  // penalty_stiffness from CaseSpec::campbell
};

// The static equilibrium at one speed. Throws EquilibriumError when Newton and the
// continuation fail; FilmClosedError and ReynoldsConvergenceError from the films propagate,
// their messages prefixed with the speed (and the bearing and film named by the bearing).
ModelState equilibrium_state(const Model& model, double speed_hz, ModelWorkspace& workspace,
                             const EquilibriumOptions& options = {});

// Throws as equilibrium_state().
LinearSystem linearize_at_equilibrium(const Model& model, double speed_hz,
                                      const OperatingPointOptions& options = {});

// Equilibria (and linearizations about them) at a sequence of nearby speeds, for one thread:
// Newton starts from the last equilibrium it found (positions as they were, ring speeds
// scaled with the shaft speed), and from the rest state when that fails or there is none.
// Its workspace also keeps the films' warm starts (pressure fields) from speed to speed.
// The result equals that from rest within the equilibrium tolerance.
class EquilibriumLinearizer {
 public:
  // How its equilibria started so far (for tests and diagnostics; in no output).
  struct Starts {
    int warm = 0;       // converged from the previous equilibrium
    int from_rest = 0;  // solved from the rest state: the first, and each fallback
    int fallbacks = 0;  // warm starts that failed (then solved from rest)
  };

  explicit EquilibriumLinearizer(const Model& model, const OperatingPointOptions& options = {});
  // Throws as equilibrium_state().
  ModelState equilibrium(double speed_hz);
  LinearSystem operator()(double speed_hz);
  ModelWorkspace& workspace() { return workspace_; }
  const Starts& starts() const { return starts_; }

 private:
  const Model& model_;
  OperatingPointOptions options_;
  ModelWorkspace workspace_;
  std::optional<ModelState> last_;
  Starts starts_;
};

}  // namespace whirl
