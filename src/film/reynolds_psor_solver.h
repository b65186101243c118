// Red-black projected SOR for the Reynolds stencil (reynolds_grid.h) with the cavitation
// laws of reynolds_cavitation.h, packed by colour along phi and, within a colour, by the
// parity of the row, so that a colour's even (odd) rows are one contiguous, branch-free
// loop; warm-started from the caller's field. On a grid mirrored in x
// (ReynoldsGrid::mirrored_in_x) only the rows k < (n_x + 1) / 2 are solved, the mid-plane
// folded onto them, and the field is mirrored (docs/numerics.md, "Reynolds film: half
// the rows on a mirrored grid").
//
// Convergence: a full sweep (both colours; every third sweep is checked) that changes no
// node by more than tolerance * max_i |p_i - p_ref| (p_ref = the ambient pressure) ends
// the iteration. The relaxation factor is the optimum for the constant-h, uncavitated problem,
// omega = 2 / (1 + sqrt(1 - rho_J^2)), rho_J = (a_phi + a_x cos(pi/(n_x+1))) / (a_phi + a_x),
// a_phi = 1/(R dphi)^2, a_x = 1/dx^2 (the slowest Jacobi mode is constant along phi).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "film/reynolds_cavitation.h"
#include "film/reynolds_grid.h"

namespace whirl {

class ReynoldsPsorSolver {
 public:
  // relaxation in (0, 2), or 0 for the estimate above.
  ReynoldsPsorSolver(const ReynoldsGrid& grid, double relaxation);

  // p (natural order) is the start value and the result; Dirichlet nodes must hold their
  // value. Returns the sweeps used, or -1 when max_sweeps passed without convergence.
  int solve(const ReynoldsStencil& s, const CavitationLaw& law, double p_ref, double tolerance,
            int max_sweeps, Eigen::VectorXd& p);

  double relaxation() const { return omega_; }

 private:
  template <CavitationKind kKind>
  int iterate(const CavitationLaw& law, double p_ref, double tolerance, int max_sweeps,
              double field_scale);
  // Also returns the start field's scale(p_ref).
  double pack(const ReynoldsStencil& s, const Eigen::VectorXd& p, double p_ref);
  void unpack(Eigen::VectorXd& p) const;
  void refresh_ghosts(int colour);
  double scale(double p_ref) const;  // max |p - p_ref| over the field
  // Offset of row k's packed node 0 in every per-colour array.
  int node0(int k) const { return (k % 2 == 0 ? even0_ : odd0_) + k / 2 * width_ + 1; }
  enum Array { kAe, kAw, kAn, kAs, kB, kP, kArrays };
  double* array(Array a, int c) { return storage_.data() + origin_ + (2 * a + c) * stride_; }
  const double* array(Array a, int c) const {
    return storage_.data() + origin_ + (2 * a + c) * stride_;
  }
  const double* interior() const { return array(kArrays, 0); }

  int n_phi_, n_x_;
  int rows_;                // rows solved: n_x, or (n_x + 1) / 2 on a mirrored grid
  int half_;                // n_phi / 2 nodes per colour and row
  int width_;               // half_ + 2 (one periodic ghost each side)
  int n_even_, n_odd_;      // solved rows k = 0, 2, ... and k = 1, 3, ...
  int even0_, odd0_;        // first entry (a ghost) of the even rows' and the odd rows' block
  double omega_;
  // Arrays of stride_ entries in one buffer, per colour: coefficients divided by a_p (zero
  // outside the nodes), the pressures; then interior (1 at the nodes, 0 elsewhere: the
  // sweeps also compute the ghosts, which the change must skip). In each, zeros up to
  // even0_, the even rows k = 0, 2, ... (width_ entries each: packed node m in column
  // m + 1, the outer columns its periodic ghosts), zeros up to odd0_, the odd rows, zeros.
  // Every array and both blocks start on a 64-byte boundary (the sweep's aligned loads, and
  // a solve time independent of the allocator: docs/numerics.md, "Reynolds SOR memory
  // layout"), and stride_ keeps the arrays off one 4 KiB offset.
  std::vector<double> storage_;
  std::size_t origin_ = 0, stride_ = 0;  // storage_[origin_] is 64-byte aligned
  std::vector<double> inv_;              // pack(): 1 / a_p of one row, natural order
  // Mirrored grid: how the last solved row meets the mid-plane, n_x even (its north
  // neighbours are its own nodes: relax_block's kFold) or odd (the middle row's north
  // neighbours are its south ones: a_n = 0 and a_s + a_n, fold_a_*).
  enum class Fold { kNone, kOntoItself, kOntoTheRowBelow };
  Fold fold_ = Fold::kNone;
  std::vector<double> fold_a_n_, fold_a_s_;
};

}  // namespace whirl
