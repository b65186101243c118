// The run-up's SUNDIALS IDA session; see ida_session.h.
#include "transient/ida_session.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <stdexcept>
#include <utility>

#include "transient/recoverable_step_error.h"

namespace whirl {
namespace {

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(fmt::format("{} failed: {}", call, IdaSession::flag_name(flag)));
}

// The Jacobian's pattern and values into IDA's matrix (CSC, or dense column-major).
void copy_jacobian(const SparseMatrix& p, const std::vector<double>& v, bool sparse, SUNMatrix jac) {
  const int n = static_cast<int>(p.rows());
  if (sparse) {
    sunindextype* ptr = SUNSparseMatrix_IndexPointers(jac);
    sunindextype* idx = SUNSparseMatrix_IndexValues(jac);
    double* data = SUNSparseMatrix_Data(jac);
    for (int c = 0; c <= n; ++c) ptr[c] = p.outerIndexPtr()[c];
    for (long k = 0; k < p.nonZeros(); ++k) {
      idx[k] = p.innerIndexPtr()[k];
      data[k] = v[k];
    }
  } else {
    double* data = SUNDenseMatrix_Data(jac);
    std::fill(data, data + static_cast<std::size_t>(n) * n, 0.0);
    for (int c = 0; c < n; ++c)
      for (int k = p.outerIndexPtr()[c]; k < p.outerIndexPtr()[c + 1]; ++k)
        data[static_cast<std::size_t>(c) * n + p.innerIndexPtr()[k]] = v[k];
  }
}

// IDA's counters and where RunupStatistics keeps them (IDAReInit resets them).
const std::pair<int (*)(void*, long*), long RunupStatistics::*> kCounters[] = {
    {IDAGetNumSteps, &RunupStatistics::steps},
    {IDAGetNumResEvals, &RunupStatistics::residual_evaluations},
    {IDAGetNumJacEvals, &RunupStatistics::jacobian_evaluations},
    {IDAGetNumErrTestFails, &RunupStatistics::error_test_failures},
    {IDAGetNumNonlinSolvIters, &RunupStatistics::nonlinear_iterations},
    {IDAGetNumNonlinSolvConvFails, &RunupStatistics::nonlinear_convergence_failures},
};

}  // namespace

IdaSession::Handles::Handles() {
  if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
}

IdaSession::Handles::~Handles() {
  if (ida) IDAFree(&ida);
  if (solver) SUNLinSolFree(solver);
  if (matrix) SUNMatDestroy(matrix);
  for (N_Vector v : {y, yp, id, atol})
    if (v) N_VDestroy(v);
  SUNContext_Free(&context);
}

N_Vector IdaSession::Handles::vector(const Eigen::VectorXd& x) {
  N_Vector v = N_VNew_Serial(x.size(), context);
  if (!v) throw std::runtime_error("N_VNew_Serial failed");
  std::copy(x.data(), x.data() + x.size(), N_VGetArrayPointer(v));
  return v;
}

std::string IdaSession::flag_name(int flag) {
  char* name = IDAGetReturnFlagName(flag);
  std::string s = name ? name : fmt::format("flag {}", flag);
  std::free(name);
  return s;
}

IdaSession::IdaSession(RunupProblem& problem, const ModelState& initial, const IdaSetup& setup)
    : problem_(problem), sparse_(setup.sparse), stops_(setup.stops), sample_spacing_(setup.sample_spacing),
      time_(setup.start_time) {
  const int n = problem.size();
  Handles& h = handles_;
  h.y = h.vector(Eigen::VectorXd::Zero(n));
  h.yp = h.vector(Eigen::VectorXd::Zero(n));
  problem.pack(initial, N_VGetArrayPointer(h.y), N_VGetArrayPointer(h.yp));
  h.id = h.vector(problem.dae().differential_id());
  h.atol = h.vector(problem.absolute_tolerances());
  h.ida = IDACreate(h.context);
  if (!h.ida) throw std::runtime_error("IDACreate failed");
  check(IDAInit(h.ida, residual_callback, setup.start_time, h.y, h.yp), "IDAInit");
  check(IDASetUserData(h.ida, this), "IDASetUserData");
  check(IDASetErrHandlerFn(h.ida, error_callback, this), "IDASetErrHandlerFn");
  check(IDASVtolerances(h.ida, setup.rtol, h.atol), "IDASVtolerances");
  check(IDASetId(h.ida, h.id), "IDASetId");
  if (problem.dae().error_test_without_algebraic()) check(IDASetSuppressAlg(h.ida, SUNTRUE), "IDASetSuppressAlg");
  // Steps no longer than the sample spacing, so that the run-up onset does not depend on
  // how far the steps stretch below it (docs/numerics.md, "Run-up: step bound at the sample
  // spacing").
  check(IDASetMaxStep(h.ida, setup.sample_spacing), "IDASetMaxStep");
  check(IDASetMaxNumSteps(h.ida, 100000), "IDASetMaxNumSteps");
  create_linear_solver(setup.sparse);
  check(IDASetStopTime(h.ida, stops_[next_stop_]), "IDASetStopTime");
}

void IdaSession::create_linear_solver(bool sparse) {
  Handles& h = handles_;
  const int n = problem_.size();
  if (sparse) {
    const long nnz = problem_.jacobian_pattern().nonZeros();
    h.matrix = SUNSparseMatrix(n, n, nnz, CSC_MAT, h.context);
    h.solver = SUNLinSol_KLU(h.y, h.matrix, h.context);
  } else {
    h.matrix = SUNDenseMatrix(n, n, h.context);
    h.solver = SUNLinSol_Dense(h.y, h.matrix, h.context);
  }
  if (!h.matrix || !h.solver) throw std::runtime_error("creating the SUNDIALS linear solver failed");
  check(IDASetLinearSolver(h.ida, h.solver, h.matrix), "IDASetLinearSolver");
  check(IDASetJacFn(h.ida, jacobian_callback), "IDASetJacFn");
}

const double* IdaSession::y() const { return N_VGetArrayPointer(handles_.y); }
const double* IdaSession::yp() const { return N_VGetArrayPointer(handles_.yp); }

bool IdaSession::fail(int flag, const char* call) {
  failure_ = IdaFailure{flag, call};
  return false;
}

void IdaSession::note_film_closed(const FilmClosedError& e, double t, const double* y) {
  events_.film_closed = e;
  events_.film_closed_time = t;
  events_.film_closed_bearing = problem_.closed_bearing(t, y);
}

bool IdaSession::start(double first_output) {
  events_.film_closed.reset();
  const int flag = IDACalcIC(handles_.ida, IDA_YA_YDP_INIT, first_output);
  if (flag < 0) return fail(flag, "IDACalcIC");
  check(IDAGetConsistentIC(handles_.ida, handles_.y, handles_.yp), "IDAGetConsistentIC");
  return true;
}

// A new BDF history at the stop just reached: each IDAReInit resets IDA's counters.
void IdaSession::restart() {
  ++next_stop_;
  add_current_counters(finished_segments_);
  check(IDAReInit(handles_.ida, time_, handles_.y, handles_.yp), "IDAReInit");
  check(IDASetStopTime(handles_.ida, stops_[next_stop_]), "IDASetStopTime");
}

bool IdaSession::advance(double tout) {
  while (time_ < tout) {
    events_.film_closed.reset();
    events_.recoverable.clear();
    const int flag = IDASolve(handles_.ida, tout, &time_, handles_.y, handles_.yp, IDA_NORMAL);
    if (flag < 0) return fail(flag, "IDASolve");
    if (flag == IDA_TSTOP_RETURN) {
      time_ = stops_[next_stop_];
      if (next_stop_ + 1 >= stops_.size()) return true;  // at the end of the run
      restart();
      if (!start(std::min(time_ + sample_spacing_, stops_[next_stop_]))) return false;
    }
  }
  return true;
}

long IdaSession::steps() const {
  long n = 0;
  IDAGetNumSteps(handles_.ida, &n);
  return n + finished_segments_.steps;
}

void IdaSession::add_current_counters(RunupStatistics& statistics) const {
  for (const auto& [get, field] : kCounters) {
    long n = 0;
    get(handles_.ida, &n);
    statistics.*field += n;
  }
}

void IdaSession::add_statistics(RunupStatistics& statistics) const {
  for (const auto& [get, field] : kCounters) statistics.*field += finished_segments_.*field;
  add_current_counters(statistics);
  IDAGetLastOrder(handles_.ida, &statistics.last_order);
  IDAGetLastStep(handles_.ida, &statistics.last_step);
}

// A closed film or a RecoverableStepError: 1 (IDA retries with a smaller step); any other
// exception: -1 (IDA stops).
template <class Body>
int IdaSession::guarded(double t, N_Vector y, Body&& body) {
  try {
    body();
    return 0;
  } catch (const FilmClosedError& e) {
    note_film_closed(e, t, N_VGetArrayPointer(y));
    return 1;
  } catch (const RecoverableStepError& e) {
    events_.recoverable = e.what();
    return 1;
  } catch (const std::exception& e) {
    events_.fatal = e.what();
    return -1;
  }
}

int IdaSession::residual_callback(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  auto& session = *static_cast<IdaSession*>(user);
  return session.guarded(t, y, [&] {
    session.problem_.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  });
}

int IdaSession::jacobian_callback(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac, void* user,
                                  N_Vector, N_Vector, N_Vector) {
  auto& session = *static_cast<IdaSession*>(user);
  return session.guarded(t, y, [&] {
    session.problem_.jacobian(t, cj, N_VGetArrayPointer(y));
    copy_jacobian(session.problem_.jacobian_pattern(), session.problem_.jacobian_values(), session.sparse_, jac);
  });
}

void IdaSession::error_callback(int, const char*, const char* function, char* message, void* user) {
  static_cast<IdaSession*>(user)->events_.ida_message = fmt::format("{}: {}", function, message);
}

}  // namespace whirl
