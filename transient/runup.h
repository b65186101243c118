// Run-ups (docs/design.md §4.8, paper Sec. 2.3): the Model integrated with SUNDIALS IDA in
// residual form F(t, y, y') = 0, y = [q, v, ring speeds, ring angles] over the free DOFs
// (supports are eliminated):
//   q' - v = 0
//   M v' + (D + Omega G) v + K q - F_b - F_g - F_u(t) = 0
//   J_R w' - T = 0          (J_R = 0 allowed: the ring speed is then algebraic)
//   theta' - w = 0
// Velocities of massless DOFs (zero rows of M) and ring speeds with J_R = 0 are algebraic
// (IDASetId); consistent initial values come from IDACalcIC. A massless DOF's row is
// replaced by v_Z - v*_Z(q, other velocities, t), v*_Z solving the massless rows' force
// balance by a nested damped Newton iteration (massless_balance.h), so IDA never iterates
// on the film's strongly nonlinear velocity dependence itself. The shaft speed follows the
// [runup] profile; the unbalance phase is its integral. The Jacobian is the analytic
// structural part plus each bearing's finite-difference coefficients on its own DOFs, its
// ring speed and (a profiled ring) its ring angle (massless rows: premultiplied by the
// inverse of their velocity block), in a dense matrix
// (small systems) or a sparse one factorized by KLU. Absolute tolerances per DOF kind:
// runup_tolerances.h.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/model.h"
#include "transient/recorder.h"

namespace whirl {

enum class RunupStatus { kCompleted, kInterrupted, kFilmClosed, kSolverFailure };
const char* to_string(RunupStatus status);  // "completed", "interrupted", ...

enum class LinearSolverKind { kAuto, kDense, kKlu };

struct RunupProgress {
  double time = 0.0;  // s (negative while settling)
  double duration = 0.0;
  double speed_hz = 0.0;
  long steps = 0;
};

struct RunupOptions {
  // Start state (positions, velocities, ring speeds; shaft speed and angle are taken from
  // the profile). Default: Model::rest_state() settled for default_settle_time.
  std::optional<ModelState> initial_state;
  // Integration at the start speed before t = 0 (not recorded); < 0: the default, i.e.
  // 0 with an initial state and kDefaultSettleTime from rest.
  double settle_time = -1.0;
  static constexpr double kDefaultSettleTime = 0.2;  // s
  // Overrides the model's [runup] section (e.g. a constant-speed settling).
  std::optional<RunupSpec> runup;
  bool record = true;        // false: only the final state (no channels, no CSV)
  std::string output_dir;    // "" : no CSV; else OUTPUT_DIR/csv_name, streamed
  std::string csv_name = "runup.csv";
  bool quiet = false;        // no progress lines on stderr
  std::function<void(const RunupProgress&)> progress;  // replaces the stderr line
  double progress_interval = 0.5;  // s of simulated time between progress reports
  const std::atomic<bool>* stop = nullptr;  // set (e.g. on SIGINT) to end the run early
  // Mass (kg; kg m^2 on a rotation) put on every zero diagonal entry of M, turning the DAE
  // into an ODE. 0: massless DOFs stay massless (their velocities algebraic, solved from
  // their force balance; the paper's Laval journals, App. A.1).
  double massless_mass = 0.0;
  // Accuracy of the massless DOFs' nested force balance as a fraction of IDA's velocity
  // tolerance (default 0.1; the reproducibility checks vary it from 0.01 to 0.3).
  double massless_accuracy = 0.1;
  // Threads that evaluate independent bearings together inside each residual and Newton
  // matrix (1: all on the caller); the results do not depend on it (docs/numerics.md,
  // "Run-up: bearings evaluated concurrently").
  int threads = 1;
  LinearSolverKind linear_solver = LinearSolverKind::kAuto;
  int dense_limit = 100;  // kAuto: dense LU up to this many unknowns, KLU above
};

struct RunupStatistics {
  long steps = 0;
  long residual_evaluations = 0;  // excluding those of finite-difference Jacobians
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long massless_iterations = 0;  // Newton steps of the massless DOFs' force balance
  long massless_balances = 0;    // its evaluations (each evaluates the bearings on them once)
  long massless_jacobians = 0;   // its difference Jacobians (a few balances each)
  // omega_v of the velocity tolerances (runup_tolerances.h): max(top shaft speed,
  // highest natural frequency of the undamped structure with the massless DOFs condensed,
  // without RunupOptions::massless_mass), rad/s; the non-film DOFs' velocity tolerance is
  // omega_v times their position tolerance.
  double velocity_tolerance_frequency = 0.0;
  int last_order = 0;
  double last_step = 0.0;  // s
  int unknowns = 0;
  bool sparse = false;     // KLU (true) or dense LU
};

struct FilmClosure {
  double time = 0.0;  // s
  double speed_hz = 0.0;
  std::string bearing;
  double eccentricity_ratio = 0.0;
};

struct RunupResult {
  RunupStatus status = RunupStatus::kCompleted;
  std::string message;     // what happened, where (empty when completed)
  double end_time = 0.0;   // last time reached, s
  ModelState final_state;  // at end_time
  Recording recording;     // every recorded row (also when interrupted or failed)
  RunupStatistics statistics;
  double wall_time_s = 0.0;
  std::vector<std::string> files;         // the CSV written, if any
  std::optional<FilmClosure> film_closed;  // kFilmClosed
  int solver_flag = 0;                     // the IDA return flag of a kSolverFailure
};

// Throws std::invalid_argument for an invalid [runup] section or initial state, and
// std::runtime_error when the CSV cannot be written; numerical trouble is a status.
RunupResult run_runup(const Model& model, const RunupOptions& options = {});

// The paper's "transient steady state" (Sec. 3.1, docs/design.md §4.5): integrate at a constant
// speed for settle_time from options.initial_state (default: rest) without recording and
// without the seeding perturbation (the steady state of the rotor's own loads); the state is
// result.final_state.
RunupResult settle_at_speed(const Model& model, double speed_hz, double settle_time,
                            RunupOptions options = {});

}  // namespace whirl
