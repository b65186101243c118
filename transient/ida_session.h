// IdaSession: one run-up's SUNDIALS IDA integration of a RunupProblem. Owns the SUNDIALS
// objects, maps the callbacks' exceptions to IDA's flags (a closed film or a
// RecoverableStepError: retry with a smaller step; anything else: stop), stops at the
// speed profile's kinks and restarts the BDF history there, summing IDA's counters over
// the segments. A failed call ends the run; failure() and events() say what happened.
// Private to transient/.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <optional>
#include <string>
#include <vector>

#include "film/film_model.h"
#include "transient/runup.h"
#include "transient/runup_problem.h"

namespace whirl {

struct IdaSetup {
  double start_time = 0.0;    // s
  double rtol = 0.0;
  double sample_spacing = 0.0;  // s: the step bound, and the first output after a restart
  bool sparse = false;        // KLU, else dense LU
  std::vector<double> stops;  // restarts, ascending; the last one ends the run
};

// What the callbacks saw, for the failure message.
struct CallbackEvents {
  std::optional<FilmClosedError> film_closed;  // the last closure seen in a callback
  double film_closed_time = 0.0;
  std::string film_closed_bearing;
  std::string fatal;        // an unexpected exception in a callback
  std::string recoverable;  // the last recoverable failure of a callback
  std::string ida_message;  // the last message of IDA's error handler
};

// The failed call that ended the run.
struct IdaFailure {
  int flag = 0;
  std::string call;
};

class IdaSession {
 public:
  // Throws std::runtime_error when SUNDIALS cannot be set up.
  IdaSession(RunupProblem& problem, const ModelState& initial, const IdaSetup& setup);
  IdaSession(const IdaSession&) = delete;
  IdaSession& operator=(const IdaSession&) = delete;

  // Consistent algebraic components and derivatives at time() (IDACalcIC towards
  // first_output). False when that failed.
  bool start(double first_output);
  // Integrates to tout (y() then the interpolated state there), restarting at the stops.
  // False when the run must end (failure() set) or the last stop is reached.
  bool advance(double tout);
  // Records the failure of call with flag (a run-up step outside IDA: flag -1); false.
  bool fail(int flag, const char* call);
  // Keeps where a film closed; the state that closed it is y at time t.
  void note_film_closed(const FilmClosedError& e, double t, const double* y);

  double time() const { return time_; }
  const double* y() const;
  const double* yp() const;  // y' at time()
  long steps() const;  // over all segments so far
  // IDA's counters summed over the segments added to statistics; its last order and step.
  void add_statistics(RunupStatistics& statistics) const;
  const std::optional<IdaFailure>& failure() const { return failure_; }
  const CallbackEvents& events() const { return events_; }

  static std::string flag_name(int flag);  // "IDA_CONV_FAIL", ...

 private:
  // The SUNDIALS objects, freed also when the constructor throws.
  struct Handles {
    SUNContext context = nullptr;
    N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
    SUNMatrix matrix = nullptr;
    SUNLinearSolver solver = nullptr;
    void* ida = nullptr;
    Handles();
    ~Handles();
    Handles(const Handles&) = delete;
    Handles& operator=(const Handles&) = delete;
    N_Vector vector(const Eigen::VectorXd& x);
  };

  void create_linear_solver(bool sparse);
  void add_current_counters(RunupStatistics& statistics) const;
  void restart();
  template <class Body>
  int guarded(double t, N_Vector y, Body&& body);
  static int residual_callback(double t, N_Vector y, N_Vector yp, N_Vector r, void* user);
  static int jacobian_callback(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac, void* user,
                               N_Vector, N_Vector, N_Vector);
  static void error_callback(int, const char*, const char* function, char* message, void* user);

  RunupProblem& problem_;
  Handles handles_;
  bool sparse_ = false;
  std::vector<double> stops_;
  std::size_t next_stop_ = 0;
  double sample_spacing_ = 0.0;
  double time_ = 0.0;
  RunupStatistics finished_segments_;  // IDA's counters of the segments before the last restart
  CallbackEvents events_;
  std::optional<IdaFailure> failure_;
};

}  // namespace whirl
