// Whirl limit cycles of a case without unbalance at constant speeds, their Floquet
// multipliers, and the Hopf type and fold at each linear onset (docs/numerics.md, "Periodic
// orbits by shooting").
#pragma once

#include <atomic>
#include <complex>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct CyclesProgressInfo {
  // "linear" (the equilibrium's sweep), "cycle", "branch" (a Hopf branch), "settle" (its
  // chunks) or "shooting" (the integrations of Newton iteration `iteration`)
  std::string stage;
  double speed_hz = 0.0;  // of the cycle or the branch's onset; 0 in "linear"
  int done = 0, total = 0;
  int iteration = 0;
};

struct CyclesRequest {
  std::vector<double> speeds_hz;  // > 0, increasing; required
  int threads = 1;                // of the equilibrium's Campbell sweep
  // Set (e.g. on SIGINT) to end after the current speed; what was computed is kept.
  const std::atomic<bool>* stop = nullptr;
  // Called before each cycle and branch orbit, and after each speed of the linear sweep
  // (serialized, from its worker threads).
  std::function<void(const CyclesProgressInfo&)> progress;
};

// A cycle at one speed; the numbers are absent unless status is "converged".
struct CycleValue {
  double speed_hz = 0.0;
  std::string status;   // "converged", "none" (the equilibrium), "failed", "quasi-periodic"
  std::string message;  // why not converged
  std::optional<double> period_s, whirl_frequency_hz;
  std::map<std::string, double> max_eps;  // per film ("NAME", "NAME.inner|outer")
  std::vector<std::complex<double>> floquet_multipliers;  // the non-trivial ones
  std::vector<double> floquet_exponents_per_s;
  std::optional<std::complex<double>> trivial_multiplier;  // ~1, the phase direction
  std::optional<double> trivial_multiplier_distance;
  std::optional<bool> stable;
  std::optional<int> newton_iterations;
  // How far the flow direction is from the trivial eigenvector of the monodromy (a check of
  // the multipliers), or None.
  std::optional<double> flow_direction_error;
  std::vector<double> frequencies_hz;  // quasi-periodic: the motion's incommensurate frequencies
};

struct HopfValue {
  double speed_hz = 0.0, frequency_hz = 0.0;  // the linear onset and its mode's frequency
  std::string type;                           // "subcritical", "supercritical", "undetermined"
  std::optional<double> fold_speed_hz, branch_speed_hz;
  std::vector<CycleValue> branch;  // by increasing amplitude
  std::string message;             // why the branch ended
};

class CycleAnalysis {
 public:
  struct Data;
  explicit CycleAnalysis(std::shared_ptr<const Data> data);
  const std::string& case_name() const;
  const std::vector<CycleValue>& cycles() const;  // one per requested speed
  const std::vector<HopfValue>& hopf() const;     // one per linear onset in range
  // Per requested speed: the equilibrium is stable (absent where its analysis failed).
  const std::vector<std::optional<bool>>& equilibrium_stable() const;
  // Per requested speed: the equilibrium's eccentricity ratio per film (empty where its
  // analysis failed).
  const std::vector<std::map<std::string, double>>& equilibrium_eps() const;
  bool interrupted() const;
  bool ok() const;  // no cycle failed, the linear sweep solved every speed
  std::string to_json(int indent = 2) const;  // `whirl cycles --json`
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;
};

// Throws InputError for bad speeds or threads; a failed cycle is a status.
CycleAnalysis cycles(const Case& c, const CyclesRequest& request);

}  // namespace whirl
