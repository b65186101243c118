// Periodic orbits of autonomous flows by shooting, and their Floquet multipliers
// (docs/numerics.md, "Periodic orbits by shooting"). Generic over a flow map x(0) -> x(T):
// Newton on x(T) - x(0) = 0 for x(0), the period T and optionally the flow's parameter,
// with components of x(0) held fixed: one is the phase condition (a Poincaré section),
// a second (with a free parameter) fixes the amplitude, so that a branch can be followed
// through a fold in the parameter. The monodromy matrix dx(T)/dx(0) comes from forward
// differences of the flow, one integration per component.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <complex>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace whirl {

// A failed integration of the flow (e.g. a closed film); the shooting shortens its step.
struct FlowError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class AutonomousFlow {
 public:
  virtual ~AutonomousFlow() = default;
  virtual int dimension() const = 0;
  // Typical size of each component: differences and the convergence test are relative to it.
  virtual Eigen::VectorXd scale() const = 0;
  // A parameter of the system (e.g. the shaft speed); only a free-parameter shooting sets it.
  virtual double parameter() const { return 0.0; }
  virtual void set_parameter(double /*p*/) { throw std::logic_error("flow without a parameter"); }
  // x(T) from x(0) = x0, and dx/dt at x(T). Throws FlowError when the integration fails.
  virtual void advance(const Eigen::VectorXd& x0, double period, Eigen::VectorXd& x_end,
                       Eigen::VectorXd& rate_end) = 0;
};

struct ShootingSpec {
  // Components (index, value) of x(0) held fixed. The first is the phase condition; with
  // free_parameter a second one fixes the amplitude and the parameter is solved for.
  std::vector<std::pair<int, double>> fixed;
  bool free_parameter = false;
};

struct ShootingOptions {
  int max_iterations = 15;
  // Converged when max |x(T) - x(0)| / scale is below this.
  double tolerance = 1e-9;
  // Forward-difference step of the monodromy, relative to scale (and of the parameter,
  // relative to |parameter|): near the square root of the flow's relative accuracy.
  double difference_step = 1e-5;
  // The converged orbit's monodromy (its Floquet multipliers): when its flow direction f
  // fails |M f - f| <= floquet_check |f| (scaled), central differences at floquet_step
  // (relative to scale; 2 n more integrations; 0: never) replace it if they pass better.
  // Integration noise over a small forward step moves multipliers clustered near 1.
  double floquet_check = 1e-3;
  double floquet_step = 0.0;
  // Largest Newton step in units of scale (longer steps are shortened to it).
  double max_step = 0.5;
  int step_halvings = 4;  // retries with half the step when the flow fails
  // A converged point where the flow moves less than this (max |dx/dt| T / scale) in a
  // period is an equilibrium.
  double equilibrium_motion = 1e-4;
  // Checked before each integration of the flow: when set, the shooting returns
  // kInterrupted with its last iterate.
  const std::atomic<bool>* stop = nullptr;
  // Called before each integration of the flow: the Newton iteration (0 for the start) and
  // the integration within it (of n + 1: the residual, then one per monodromy column).
  std::function<void(int iteration, int integration, int integrations)> progress;
};

// kEquilibrium: Newton closed x(T) = x(0) at a rest point of the flow (it does so for any
// T there), not on a cycle. kInterrupted: the stop flag was set.
enum class ShootingStatus { kConverged, kNotConverged, kFailed, kEquilibrium, kInterrupted };
// "converged" | "not_converged" | "failed" | "equilibrium" | "interrupted"
const char* to_string(ShootingStatus s);

struct PeriodicOrbit {
  ShootingStatus status = ShootingStatus::kFailed;
  std::string message;  // why it did not converge (empty when converged)
  Eigen::VectorXd x0;   // a point of the orbit
  double period = 0.0;
  double parameter = 0.0;
  Eigen::MatrixXd monodromy;  // dx(T)/dx(0) at x0 (at the last iterate when not converged)
  int iterations = 0;
  double residual = 0.0;  // max |x(T) - x(0)| / scale at x0
  // |M f - f| / |f| (scaled) of the converged monodromy, f the flow's direction: its accuracy.
  double flow_direction_error = 0.0;
};

// Throws std::invalid_argument for inconsistent sizes or fixed components.
PeriodicOrbit shoot_periodic_orbit(AutonomousFlow& flow, const Eigen::VectorXd& x0, double period,
                                   const ShootingSpec& spec, const ShootingOptions& options = {});

struct FloquetMultipliers {
  // All eigenvalues of the monodromy; trivial is the one nearest to 1 (the flow's direction).
  std::vector<std::complex<double>> all;
  std::complex<double> trivial;
  double trivial_distance = 0.0;  // |trivial - 1|
  std::vector<std::complex<double>> nontrivial;  // by decreasing modulus
  std::vector<double> exponents;  // ln|mu| / T of the nontrivial ones, 1/s
  bool stable = false;            // every nontrivial |mu| < 1
};

FloquetMultipliers floquet_multipliers(const Eigen::MatrixXd& monodromy, double period);

}  // namespace whirl
