// The run-up's iteration matrix; see runup_jacobian.h.
#include "transient/runup_jacobian.h"

#include <Eigen/LU>
#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

#include "rotor/sparse_triplets.h"
#include "transient/recoverable_step_error.h"

namespace whirl {
namespace {

// The structural parts: constant (K, D, -1 of q' - v and theta' - w), times cj (I, M,
// J_R) and times Omega (G).
struct StructuralParts {
  Triplets constant, mass_like, gyroscopic;
};

StructuralParts structural_parts(const ReducedDae& dae) {
  StructuralParts s;
  for (int k = 0; k < dae.num_free(); ++k) {
    s.mass_like.emplace_back(dae.position_index(k), dae.position_index(k), 1.0);
    s.constant.emplace_back(dae.position_index(k), dae.velocity_index(k), -1.0);
  }
  append_triplets(s.constant, dae.stiffness(), dae.velocity_index(0), dae.position_index(0));
  append_triplets(s.constant, dae.damping(), dae.velocity_index(0), dae.velocity_index(0));
  append_triplets(s.mass_like, dae.mass(), dae.velocity_index(0), dae.velocity_index(0));
  append_triplets(s.gyroscopic, dae.gyroscopic(), dae.velocity_index(0), dae.velocity_index(0));
  for (int r = 0; r < dae.num_rings(); ++r) {
    s.mass_like.emplace_back(dae.ring_speed_index(r), dae.ring_speed_index(r), dae.model().ring_inertia(r));
    s.mass_like.emplace_back(dae.ring_angle_index(r), dae.ring_angle_index(r), 1.0);
    s.constant.emplace_back(dae.ring_angle_index(r), dae.ring_speed_index(r), -1.0);
  }
  return s;
}

// part's values on exactly pattern (explicit zeros included), so the parts add up entrywise.
std::vector<double> on_pattern(const Triplets& part, const Triplets& all, const SparseMatrix& pattern) {
  Triplets u = part;
  u.insert(u.end(), all.begin(), all.end());
  SparseMatrix m(pattern.rows(), pattern.cols());
  m.setFromTriplets(u.begin(), u.end());
  m.makeCompressed();
  if (m.nonZeros() != pattern.nonZeros())
    throw std::logic_error("run-up Jacobian: a structural part left the common pattern");
  return std::vector<double>(m.valuePtr(), m.valuePtr() + m.nonZeros());
}

}  // namespace

int RunupJacobian::output_row(const BearingPlacement& p, int output) const {
  if (output < static_cast<int>(p.dofs.size())) {
    const int k = dae_.free_index(p.dofs[output]);
    return k < 0 ? -1 : dae_.velocity_index(k);
  }
  return dae_.ring_speed_index(p.ring);
}

// Bearing blocks: rows of the local outputs, columns of the local inputs. Massless rows
// become A^-1 times their block (condense_massless()): each takes the union of their
// columns, and every massless velocity column.
RunupJacobian::RunupJacobian(const ReducedDae& dae) : dae_(dae) {
  const int n = dae.size();
  const StructuralParts parts = structural_parts(dae);
  Triplets all;
  for (const BearingPlacement& p : dae.model().bearings) {
    const int outs = static_cast<int>(p.dofs.size()) + (p.ring >= 0 ? 1 : 0);
    for (int a = 0; a < outs; ++a) {
      const int row = output_row(p, a);
      if (row < 0) continue;
      for (int dof : p.dofs) {
        if (dae.free_index(dof) < 0) continue;
        all.emplace_back(row, dae.position_index(dae.free_index(dof)), 0.0);
        all.emplace_back(row, dae.velocity_index(dae.free_index(dof)), 0.0);
      }
      if (p.ring >= 0) all.emplace_back(row, dae.ring_speed_index(p.ring), 0.0);
      if (p.ring >= 0 && p.bearing->loads_depend_on_ring_angle())
        all.emplace_back(row, dae.ring_angle_index(p.ring), 0.0);
    }
  }
  for (const Triplets* t : {&parts.constant, &parts.mass_like, &parts.gyroscopic})
    for (const auto& e : *t) all.emplace_back(e.row(), e.col(), 0.0);
  std::vector<bool> massless_row(n, false), massless_column(n, false);
  for (int k : dae.massless()) massless_row[dae.velocity_index(k)] = massless_column[dae.velocity_index(k)] = true;
  for (const auto& e : all)
    if (massless_row[e.row()]) massless_column[e.col()] = true;
  for (int c = 0; c < n; ++c)
    if (massless_column[c]) massless_columns_.push_back(c);
  for (int k : dae.massless())
    massless_velocity_column_.push_back(static_cast<int>(
        std::lower_bound(massless_columns_.begin(), massless_columns_.end(), dae.velocity_index(k)) -
        massless_columns_.begin()));
  for (int k : dae.massless())
    for (int c : massless_columns_) all.emplace_back(dae.velocity_index(k), c, 0.0);
  pattern_.resize(n, n);
  pattern_.setFromTriplets(all.begin(), all.end());
  pattern_.makeCompressed();
  constant_ = on_pattern(parts.constant, all, pattern_);
  mass_like_ = on_pattern(parts.mass_like, all, pattern_);
  gyroscopic_ = on_pattern(parts.gyroscopic, all, pattern_);
  values_.assign(pattern_.nonZeros(), 0.0);
  locate_bearing_blocks();
  locate_massless_entries();
}

// The position of (row, col) in values_ (-1 for a fixed DOF's row or column).
long RunupJacobian::position(int row, int col) const {
  if (row < 0 || col < 0) return -1;
  const int* inner = pattern_.innerIndexPtr();
  const int* begin = inner + pattern_.outerIndexPtr()[col];
  const int* end = inner + pattern_.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw std::logic_error("run-up Jacobian: bearing entry outside the pattern");
  return it - inner;
}

void RunupJacobian::locate_bearing_blocks() {
  for (const BearingPlacement& p : dae_.model().bearings) {
    BearingBlock blk;
    blk.inputs = static_cast<int>(p.dofs.size());
    blk.outputs = blk.inputs + (p.ring >= 0 ? 1 : 0);
    const bool ring_angle = p.ring >= 0 && p.bearing->loads_depend_on_ring_angle();
    for (int a = 0; a < blk.outputs; ++a) {
      const int row = output_row(p, a);
      for (int j = 0; j < blk.inputs; ++j) {
        const int k = dae_.free_index(p.dofs[j]);
        blk.stiffness[a][j] = k < 0 ? -1 : position(row, dae_.position_index(k));
        blk.damping[a][j] = k < 0 ? -1 : position(row, dae_.velocity_index(k));
      }
      blk.ring_speed[a] = p.ring >= 0 ? position(row, dae_.ring_speed_index(p.ring)) : -1;
      blk.ring_angle[a] = ring_angle ? position(row, dae_.ring_angle_index(p.ring)) : -1;
    }
    blocks_.push_back(blk);
  }
}

void RunupJacobian::locate_massless_entries() {
  for (int k : dae_.massless())
    for (int c : massless_columns_) massless_entries_.push_back(position(dae_.velocity_index(k), c));
}

void RunupJacobian::assemble(double cj, const ModelState& s, ModelWorkspace& ws, TaskTeam& team) {
  const double omega = s.shaft_speed;
  for (std::size_t p = 0; p < values_.size(); ++p)
    values_[p] = constant_[p] + cj * mass_like_[p] + omega * gyroscopic_[p];
  const Model& model = dae_.model();
  coefficients_.resize(model.bearings.size());
  team.run(static_cast<int>(model.bearings.size()), [&](int b) {
    const BearingPlacement& bp = model.bearings[b];
    // A Newton matrix: forward differences suffice for a floating ring (Bearing::coefficients,
    // half its film solves); a journal's massless velocities near the wall (eps ~ 0.98, whirl
    // cycles) need the central ones for IDA's corrector to converge (docs/numerics.md).
    const Differences differences = bp.bearing->has_ring() ? Differences::kForward : Differences::kCentral;
    coefficients_[b] = bp.bearing->coefficients(bearing_input(bp, s), *ws.bearings[b], differences);
  });
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingCoefficients& c = coefficients_[b];
    const BearingBlock& blk = blocks_[b];
    for (int a = 0; a < blk.outputs; ++a) {
      for (int j = 0; j < blk.inputs; ++j) {
        if (blk.stiffness[a][j] >= 0) values_[blk.stiffness[a][j]] += c.stiffness(a, j);
        if (blk.damping[a][j] >= 0) values_[blk.damping[a][j]] += c.damping(a, j);
      }
      if (blk.ring_speed[a] >= 0) values_[blk.ring_speed[a]] += c.ring_speed(a);
      if (blk.ring_angle[a] >= 0) values_[blk.ring_angle[a]] += c.ring_angle(a);
    }
  }
}

void RunupJacobian::condense_massless(double t) {
  const int nz = static_cast<int>(dae_.massless().size()), nc = static_cast<int>(massless_columns_.size());
  if (nz == 0) return;
  Eigen::MatrixXd rows(nz, nc), a(nz, nz);
  for (int i = 0; i < nz; ++i)
    for (int c = 0; c < nc; ++c) rows(i, c) = values_[massless_entries_[i * nc + c]];
  for (int i = 0; i < nz; ++i)
    for (int j = 0; j < nz; ++j) a(i, j) = rows(i, massless_velocity_column_[j]);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible())
    throw RecoverableStepError(fmt::format("singular force balance of the massless DOFs at t = {:.6g} s", t));
  const Eigen::MatrixXd x = lu.solve(rows);
  for (int i = 0; i < nz; ++i)
    for (int c = 0; c < nc; ++c) values_[massless_entries_[i * nc + c]] = x(i, c);
}

}  // namespace whirl
