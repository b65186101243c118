// Continuation in the static load, shared by the single-film bearing analysis and the
// model equilibrium (docs/numerics.md, "Load continuation and acceptance"): the load is
// ramped from a fraction of it to the full load, each level starting from the last one
// that converged; a level that fails is retried closer to that one.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace whirl {

struct LoadContinuationOptions {
  double first_scale = 1.0 / 16.0;  // the first level, as a fraction of the full load
  double growth = 2.0;  // each level is this times the last that converged (capped at 1)
  // Failed levels allowed: before any level converged the first is halved, afterwards the
  // growth factor is square-rooted (2, 1.41, 1.19, ...).
  int max_cuts = 8;
};

struct LoadLevel {
  bool converged = false;
  Eigen::VectorXd x;   // the solution at this level (the last iterate when not converged)
  std::string reason;  // why it did not converge
};

// Solves the problem at `scale` of the load from `start`.
using LoadLevelSolver = std::function<LoadLevel(double scale, const Eigen::VectorXd& start)>;

struct LoadContinuation {
  double reached = 0.0;  // the last scale that converged; 1: the full load
  Eigen::VectorXd x;     // the solution there (`start` when none converged)
  LoadLevel last;        // the last level tried (at the full load when reached == 1)
  double last_scale = 0.0;
  // "load continuation stalled at S of the load (reason)"; empty when reached == 1.
  std::string failure;
};

LoadContinuation continue_in_load(const LoadLevelSolver& solve, const Eigen::VectorXd& start,
                                  const LoadContinuationOptions& options = {});

}  // namespace whirl
