// RunupJacobian: the sparsity pattern and values of the run-up's iteration matrix
// dF/dy + cj dF/dy' over ReducedDae's layout: the structural part A0 + cj A1 + Omega A2,
// each bearing's coefficients on its own DOFs, ring speed and (when its loads depend on
// it) ring angle, and the massless rows premultiplied by the inverse of their velocity
// block (implicit function theorem on their force balance). Private to transient/.
#pragma once

#include <vector>

#include "transient/reduced_dae.h"

namespace whirl {

class RunupJacobian {
 public:
  explicit RunupJacobian(const ReducedDae& dae);

  const SparseMatrix& pattern() const { return pattern_; }
  const std::vector<double>& values() const { return values_; }  // on pattern(), CSC order
  // The structural part and the bearings' coefficients at s (ws: their workspaces), the
  // bearings evaluated concurrently on team and added in bearing order.
  void assemble(double cj, const ModelState& s, ModelWorkspace& ws, TaskTeam& team);
  // The massless rows d(v_Z - v*_Z) = A^-1 dg, A = dg/dv_Z from the assembled rows dg/dy.
  // Throws RecoverableStepError when A is singular (t only for the message).
  void condense_massless(double t);

 private:
  static constexpr int kMaxOutputs = kMaxBearingPositions + 1;
  // Positions in values() of one bearing's local block (-1: fixed DOF, or a ring angle
  // its loads do not depend on).
  struct BearingBlock {
    int outputs = 0, inputs = 0;
    long stiffness[kMaxOutputs][kMaxBearingPositions];
    long damping[kMaxOutputs][kMaxBearingPositions];
    long ring_speed[kMaxOutputs];
    long ring_angle[kMaxOutputs];
  };

  int output_row(const BearingPlacement& p, int output) const;
  long position(int row, int col) const;
  void locate_bearing_blocks();
  void locate_massless_entries();

  const ReducedDae& dae_;
  SparseMatrix pattern_;
  // J = constant + cj * mass_like + Omega * gyroscopic + bearings, each part on pattern_.
  std::vector<double> constant_, mass_like_, gyroscopic_, values_;
  std::vector<BearingBlock> blocks_;
  std::vector<BearingCoefficients> coefficients_;  // per bearing, of the last assemble()
  // The columns of the massless rows, the positions of those entries in values_
  // (row-major over massless DOF and column), and of each v_Z among the columns.
  std::vector<int> massless_columns_, massless_velocity_column_;
  std::vector<long> massless_entries_;
};

}  // namespace whirl
