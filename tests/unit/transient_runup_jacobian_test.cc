// RunupJacobian (transient/runup_jacobian.h): the floating ring's rows of the run-up's
// Newton matrix (the ring-speed row and the loads' rows on journal and ring) against
// central differences of the residual, on an eccentric, squeezed state of the
// turbocharger's ring dimensions with short films.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/case_reader.h"
#include "support/floating_ring_case.h"
#include "transient/runup_problem.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSpeedHz = 1000.0;  // the case's constant speed
constexpr double kInnerClearance = 12.5e-6;

// values is on pattern in CSC order; 0 off the pattern.
double entry(const SparseMatrix& pattern, const std::vector<double>& values, int row, int col) {
  for (int p = pattern.outerIndexPtr()[col]; p < pattern.outerIndexPtr()[col + 1]; ++p)
    if (pattern.innerIndexPtr()[p] == row) return values[p];
  return 0.0;
}

// With cj = 0 the matrix is dF/dy. Columns: every position and velocity and the ring speed;
// tolerance ten times the relative truncation of the matrix's forward differences (the
// step 1e-4 c_i over the inner film's gap c_i (1 - eps)) of the row's largest entry.
TEST(RunupJacobian, FloatingRingRowsAreTheResidualsDerivatives) {
  const Model model = build_model(read_case_string(test::kFloatingRingCase, "ring.toml"));
  const SpeedProfile profile = SpeedProfile::constant(kSpeedHz);
  RunupProblem problem(model, profile, 0.0, 1e-9, 1e-8, kTwoPi * kSpeedHz);
  const ReducedDae& dae = problem.dae();
  ModelState s = model.rest_state();
  const std::vector<int>& dofs = model.bearings[0].dofs;  // journal y, z, ring y, z
  const double q[4] = {9e-6, -4e-6, 6e-6, 5e-6}, v[4] = {0.02, -0.01, -0.005, 0.01};
  for (int i = 0; i < 4; ++i) {
    s.q(dofs[i]) = q[i];
    s.v(dofs[i]) = v[i];
  }
  s.ring_speed(0) = 0.3 * kTwoPi * kSpeedHz;
  const double eps = std::hypot(q[0] - q[2], q[1] - q[3]) / kInnerClearance;
  const double truncation = 1e-4 / (1.0 - eps);
  const int n = problem.size();
  std::vector<double> y(n), yp(n), plus(n), minus(n);
  problem.pack(s, y.data(), yp.data());
  problem.jacobian(0.0, 0.0, y.data());
  const std::vector<double> values = problem.jacobian_values();
  std::vector<int> rows = {dae.ring_speed_index(0)}, cols = {dae.ring_speed_index(0)};
  for (int k = 0; k < dae.num_free(); ++k) {
    rows.push_back(dae.velocity_index(k));
    cols.push_back(dae.position_index(k));
    cols.push_back(dae.velocity_index(k));
  }
  for (int row : rows) {
    std::vector<double> derivative(n, 0.0);
    double scale = 0.0;
    for (int col : cols) {
      const double h = col == dae.ring_speed_index(0) ? 1e-4 * s.ring_speed(0)
                       : col < dae.num_free()          ? 1e-4 * kInnerClearance
                                                       : 1e-4 * kInnerClearance * kTwoPi * kSpeedHz;
      std::vector<double> yh = y;
      yh[col] = y[col] + h;
      problem.residual(0.0, yh.data(), yp.data(), plus.data());
      yh[col] = y[col] - h;
      problem.residual(0.0, yh.data(), yp.data(), minus.data());
      derivative[col] = (plus[row] - minus[row]) / (2.0 * h);
      scale = std::max(scale, std::abs(derivative[col]));
    }
    ASSERT_GT(scale, 0.0) << "row " << row;
    for (int col : cols)
      EXPECT_NEAR(entry(problem.jacobian_pattern(), values, row, col), derivative[col], 10.0 * truncation * scale)
          << "row " << row << ", column " << col;
  }
}

}  // namespace
}  // namespace whirl
