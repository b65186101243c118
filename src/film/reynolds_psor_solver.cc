// Red-black projected SOR on the colour-packed Reynolds stencil (reynolds_psor_solver.h).
#include "film/reynolds_psor_solver.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace whirl {

// Colour c, row k: packed index m holds the node j = 2 m + s, s = (k + c) % 2. Its phi
// neighbours are the other colour's packed m + s (east) and m + s - 1 (west) in the same
// row, its x neighbours the other colour's packed m in rows k +- 1. s is the same for all
// even (all odd) rows of a colour, and with the rows stored by parity the x neighbours of
// an even (odd) row are a fixed offset away: each block of rows is one loop (relax_block).
ReynoldsPsorSolver::ReynoldsPsorSolver(const ReynoldsGrid& grid, double relaxation)
    : n_phi_(grid.n_phi()),
      n_x_(grid.n_x()),
      rows_(grid.mirrored_in_x() ? (n_x_ + 1) / 2 : n_x_),
      half_(grid.n_phi() / 2),
      width_(half_ + 2),
      n_even_((rows_ + 1) / 2),
      n_odd_(rows_ / 2) {
  if (rows_ < n_x_) fold_ = n_x_ % 2 == 0 ? Fold::kOntoItself : Fold::kOntoTheRowBelow;
  const double a_x = 1.0 / (grid.dx() * grid.dx());
  const double a_phi = grid.phi_weight();
  const double rho = (a_phi + a_x * std::cos(std::numbers::pi / (n_x_ + 1))) / (a_phi + a_x);
  omega_ = relaxation > 0.0 ? relaxation : 2.0 / (1.0 + std::sqrt(1.0 - rho * rho));
  // 8 doubles = 64 bytes. Zero entries before each block and after the last one: the
  // sweeps read one entry before and up to one row after a block.
  constexpr std::size_t kLine = 8;
  const auto round_up = [](std::size_t n) { return (n + kLine - 1) / kLine * kLine; };
  even0_ = kLine;
  odd0_ = static_cast<int>(round_up(even0_ + (n_even_ + 1) * width_));
  stride_ = round_up(odd0_ + (n_odd_ + 1) * width_ + 1);
  while ((stride_ * sizeof(double) + 512) % 4096 < 1024) stride_ += kLine;
  storage_.assign((2 * kArrays + 1) * stride_ + kLine, 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(storage_.data());
  origin_ = (kLine - address / sizeof(double) % kLine) % kLine;
  double* inner = storage_.data() + origin_ + 2 * kArrays * stride_;
  for (int k = 0; k < rows_; ++k) std::fill_n(inner + node0(k), half_, 1.0);
  inv_.resize(n_phi_);
  if (fold_ == Fold::kOntoTheRowBelow) {
    fold_a_n_.assign(n_phi_, 0.0);
    fold_a_s_.resize(n_phi_);
  }
}

// AVX-512 and AVX2/FMA clones of the loops over the nodes, chosen at load time (GCC on
// x86-64 only; not when the whole build already targets AVX2 or better, e.g. WHIRL_NATIVE).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define WHIRL_ROW_KERNEL_ATTRIBUTES \
  [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]]
#else
#define WHIRL_ROW_KERNEL_ATTRIBUTES
#endif

namespace {

constexpr std::int64_t kMagnitudeBits = 0x7fffffffffffffff;  // all but the sign bit

// One colour's packed row: coefficients divided by a_p, and the pressures.
struct PackedRow {
  double *ae, *aw, *an, *as, *b, *p;
};

// Natural-order row (n = 2 half nodes) into the packed rows of its even and odd nodes;
// returns max |p - p_ref| over the row (as bits, see ReynoldsPsorSolver::scale()). One
// loop per array: GCC vectorizes these (one loop over all arrays it does not). Without
// kCoefficients only the pressures; inv holds 1 / a_p of the row, or of the previous row
// when new_inv is false (the same a_p).
template <bool kCoefficients>
WHIRL_ROW_KERNEL_ATTRIBUTES std::int64_t pack_row(
    int half, const double* __restrict a_e, const double* __restrict a_w,
    const double* __restrict a_n, const double* __restrict a_s, const double* __restrict a_p,
    const double* __restrict b, const double* __restrict p, double p_ref, PackedRow even,
    PackedRow odd, bool new_inv, double* __restrict inv) {
  if constexpr (kCoefficients) {
    // Rows scaled by 1/a_p: the Gauss-Seidel value is then a plain weighted sum.
    if (new_inv) {
      for (int m = 0; m < 2 * half; ++m) inv[m] = 1.0 / a_p[m];
    }
    const auto scaled = [&](const double* __restrict in, double* __restrict out_even,
                            double* __restrict out_odd) {
      for (int m = 0; m < half; ++m) {
        out_even[m] = in[2 * m] * inv[2 * m];
        out_odd[m] = in[2 * m + 1] * inv[2 * m + 1];
      }
    };
    scaled(a_e, even.ae, odd.ae);
    scaled(a_w, even.aw, odd.aw);
    scaled(a_n, even.an, odd.an);
    scaled(a_s, even.as, odd.as);
    scaled(b, even.b, odd.b);
  }
  double* __restrict p_even = even.p;
  double* __restrict p_odd = odd.p;
  std::int64_t out = 0;
  for (int m = 0; m < 2 * half; ++m) {
    const std::int64_t bits = std::bit_cast<std::int64_t>(p[m] - p_ref) & kMagnitudeBits;
    out = bits > out ? bits : out;
  }
  for (int m = 0; m < half; ++m) {
    p_even[m] = p[2 * m];
    p_odd[m] = p[2 * m + 1];
  }
  return out;
}

}  // namespace

// Row k's even nodes j = 2 m belong to colour k % 2, its odd ones to the other colour: one
// pass over the row fills both (unit-stride reads). h does not depend on x, so most rows of
// the stencil are the same (ReynoldsGrid::assemble): a row that repeats the previous one
// (ReynoldsStencil::repeats) copies that row's packed coefficients (same nodes, other
// colour), and the divisions, a third of the packing, are made only for a row whose a_p
// differs from the previous row's. On a mirrored grid of odd n_x the middle row's north
// neighbour is the mirror image of its south one (fold_a_*).
double ReynoldsPsorSolver::pack(const ReynoldsStencil& s, const Eigen::VectorXd& p,
                                double p_ref) {
  const bool known = static_cast<int>(s.repeats.size()) == n_x_;
  std::int64_t bits = 0;
  for (int k = 0; k < rows_; ++k) {
    const int i0 = n_phi_ * k, q0 = node0(k);
    const double* a_n = s.a_n.data() + i0;
    const double* a_s = s.a_s.data() + i0;
    const bool folded = k == rows_ - 1 && fold_ == Fold::kOntoTheRowBelow;
    const bool copy = k > 0 && known && s.repeats[k] && !folded;
    const double* a_p = s.a_p.data() + i0;
    const bool new_inv =
        k == 0 || (!copy && std::memcmp(a_p, a_p - n_phi_, n_phi_ * sizeof(double)) != 0);
    auto row = [&](int c) {
      return PackedRow{array(kAe, c) + q0, array(kAw, c) + q0, array(kAn, c) + q0,
                       array(kAs, c) + q0, array(kB, c) + q0,  array(kP, c) + q0};
    };
    auto* kernel = copy ? &pack_row<false> : &pack_row<true>;
    if (folded) {
      for (int j = 0; j < n_phi_; ++j) fold_a_s_[j] = a_s[j] + a_n[j];
      a_n = fold_a_n_.data();
      a_s = fold_a_s_.data();
    }
    bits = std::max(bits, kernel(half_, s.a_e.data() + i0, s.a_w.data() + i0, a_n, a_s, a_p,
                                 s.b.data() + i0, p.data() + i0, p_ref, row(k & 1),
                                 row(1 - (k & 1)), new_inv, inv_.data()));
    if (!copy) continue;
    const int q_prev = node0(k - 1);
    for (int c = 0; c < 2; ++c) {
      for (Array a : {kAe, kAw, kAn, kAs, kB}) {
        std::copy_n(array(a, 1 - c) + q_prev, half_, array(a, c) + q0);
      }
    }
  }
  for (int c = 0; c < 2; ++c) refresh_ghosts(c);
  return std::max(std::bit_cast<double>(bits), kPressureScaleFloor);
}

// Mirrored grid: row k also into row n_x - 1 - k.
void ReynoldsPsorSolver::unpack(Eigen::VectorXd& p) const {
  for (int k = 0; k < rows_; ++k) {
    const int q0 = node0(k);
    const double* __restrict even = array(kP, k & 1) + q0;
    const double* __restrict odd = array(kP, 1 - (k & 1)) + q0;
    double* __restrict out = p.data() + n_phi_ * k;
    for (int m = 0; m < half_; ++m) {
      out[2 * m] = even[m];
      out[2 * m + 1] = odd[m];
    }
    const int mirror = n_x_ - 1 - k;
    if (rows_ < n_x_ && mirror != k) std::copy_n(out, n_phi_, p.data() + n_phi_ * mirror);
  }
}

// Block by block (rows width_ apart): a plain strided loop, called after every half-sweep.
void ReynoldsPsorSolver::refresh_ghosts(int c) {
  const int first[2] = {even0_, odd0_}, rows[2] = {n_even_, n_odd_};
  for (int blk = 0; blk < 2; ++blk) {
    double* row = array(kP, c) + first[blk] + 1;
    for (int r = 0; r < rows[blk]; ++r, row += width_) {
      row[-1] = row[half_ - 1];
      row[half_] = row[0];
    }
  }
}

namespace {

// max |p - p_ref| over the entries with interior 1 (as bits, see scale()).
WHIRL_ROW_KERNEL_ATTRIBUTES std::int64_t max_deviation(int n, const double* __restrict p,
                                                       const double* __restrict interior,
                                                       double p_ref) {
  std::int64_t out = 0;
  for (int q = 0; q < n; ++q) {
    const double d = (p[q] - p_ref) * interior[q];
    const std::int64_t bits = std::bit_cast<std::int64_t>(d) & kMagnitudeBits;
    out = bits > out ? bits : out;
  }
  return out;
}

}  // namespace

// The maxima here and in the kernels are taken over the bit patterns of the magnitudes as
// int64 (for nonnegative doubles the same order, and a NaN compares above every finite
// value): an integer maximum is associative, so the reduction vectorizes, which a
// floating-point one does not without -ffast-math. One loop over both blocks of a colour,
// the ghosts and the padding between them masked by interior.
double ReynoldsPsorSolver::scale(double p_ref) const {
  const int n = odd0_ + n_odd_ * width_ - even0_;
  std::int64_t out = 0;
  for (int c = 0; c < 2; ++c) {
    out = std::max(out, max_deviation(n, array(kP, c) + even0_, interior() + even0_, p_ref));
  }
  return std::max(std::bit_cast<double>(out), kPressureScaleFloor);
}

namespace {

// One block of rows of one colour as a single loop over n entries, ghost columns included
// (their coefficients are zero; refresh_ghosts() overwrites what the loop leaves there):
// east and west neighbours at the other colour's q + s and q + s - 1, north and south at
// q + north and q + south. With kTrack, returns the largest change at the nodes (maximum of
// the bit patterns, see scale()). kFold: the row whose north neighbour is the node itself,
// its own value in gs and the step times 1 + x + x^2 ~ 1 / (1 - x), x = a_n G'(gs)
// (docs/numerics.md, "Reynolds film: half the rows on a mirrored grid").
template <CavitationKind kKind, bool kTrack, bool kFold = false>
WHIRL_ROW_KERNEL_ATTRIBUTES double relax_block(
    int n, int s, int north, int south, double w, const CavitationLaw law,
    double* __restrict pc, const double* __restrict po, const double* __restrict ae,
    const double* __restrict aw, const double* __restrict an, const double* __restrict as,
    const double* __restrict bb, const double* __restrict interior) {
  std::int64_t change = 0;
  const double* __restrict pe = po + s;
  const double* __restrict pn = po + north;
  const double* __restrict ps = po + south;
  for (int q = 0; q < n; ++q) {
    const double old = pc[q];
    // b first: four fused multiply-adds.
    const double north_value = kFold ? old : pn[q];
    const double gs =
        bb[q] + ae[q] * pe[q] + aw[q] * pe[q - 1] + an[q] * north_value + as[q] * ps[q];
    double next, step = w;
    if constexpr (kFold) {
      const double slope = kKind == CavitationKind::kSmooth ? law.smooth_slope(gs) : 1.0;
      const double x = an[q] * slope;
      step = w * (1.0 + x * (1.0 + x));
    }
    if constexpr (kKind == CavitationKind::kGumbel) {
      next = old + step * (gs - old);
    } else if constexpr (kKind == CavitationKind::kReynolds) {
      next = old + step * (gs - old);
      next = next > law.p_cav ? next : law.p_cav;
    } else {
      next = old + step * (law.smooth_value(gs) - old);
    }
    pc[q] = next;
    if constexpr (kTrack) {
      const double d = (next - old) * interior[q];
      const std::int64_t bits = std::bit_cast<std::int64_t>(d) & kMagnitudeBits;
      change = bits > change ? bits : change;
    }
  }
  return std::bit_cast<double>(change);
}

}  // namespace

template <CavitationKind kKind>
int ReynoldsPsorSolver::iterate(const CavitationLaw& law, double p_ref, double tolerance,
                                int max_sweeps, double field_scale) {
  // Blocks (even rows, odd rows): first entry (row's ghost column) and length, and the
  // offsets of the x neighbours (rows k + 1, k - 1) in the other colour's array.
  const int first[2] = {even0_, odd0_}, length[2] = {n_even_ * width_, n_odd_ * width_};
  const int north[2] = {odd0_ - even0_, even0_ - odd0_ + width_};
  const int south[2] = {north[0] - width_, north[1] - width_};
  // The field's scale max|p - p_ref| is refreshed only when a sweep's change is small
  // enough to possibly meet the criterion (a scale that is too large would loosen it), or
  // so large against the scale that the field is still being built up (a cold start from
  // p_ref: a scale that stays too small would tighten the criterion to roundoff), which
  // keeps the sweep loop lean. Every kCheckEvery-th sweep tracks its change (at most
  // kCheckEvery - 1 extra sweeps; tracking costs about a fifth of a sweep).
  constexpr int kCheckEvery = 3;
  constexpr double kGrowing = 1e-2;
  // Fold::kOntoItself: the last solved row, the last row of its block, by the fold kernel.
  const int fold_block = fold_ == Fold::kOntoItself ? (rows_ - 1) % 2 : -1;
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    const bool track = sweep % kCheckEvery == 0 || sweep == max_sweeps;
    auto* kernel = track ? &relax_block<kKind, true> : &relax_block<kKind, false>;
    auto* fold_kernel = track ? &relax_block<kKind, true, true> : &relax_block<kKind, false, true>;
    double change = 0.0;
    for (int c = 0; c < 2; ++c) {
      const int o = 1 - c;
      for (int blk = 0; blk < 2; ++blk) {
        const auto relax = [&](auto* k, int q, int n) {
          change = std::max(change, k(n, (c + blk) & 1, north[blk], south[blk], omega_, law,
                                      array(kP, c) + q, array(kP, o) + q, array(kAe, c) + q,
                                      array(kAw, c) + q, array(kAn, c) + q, array(kAs, c) + q,
                                      array(kB, c) + q, interior() + q));
        };
        if (blk != fold_block) {
          relax(kernel, first[blk], length[blk]);
        } else {
          relax(kernel, first[blk], length[blk] - width_);
          relax(fold_kernel, first[blk] + length[blk] - width_, width_);
        }
      }
      refresh_ghosts(c);  // read by the other colour's next half-sweep
    }
    if (!track) continue;
    if (change <= tolerance * field_scale || change > kGrowing * field_scale) {
      field_scale = scale(p_ref);
      if (change <= tolerance * field_scale) return sweep;
    }
  }
  return -1;
}

int ReynoldsPsorSolver::solve(const ReynoldsStencil& s, const CavitationLaw& law, double p_ref,
                              double tolerance, int max_sweeps, Eigen::VectorXd& p) {
  const double field_scale = pack(s, p, p_ref);
  int sweeps = -1;
  switch (law.kind) {
    case CavitationKind::kGumbel:
      sweeps = iterate<CavitationKind::kGumbel>(law, p_ref, tolerance, max_sweeps, field_scale);
      break;
    case CavitationKind::kReynolds:
      sweeps = iterate<CavitationKind::kReynolds>(law, p_ref, tolerance, max_sweeps, field_scale);
      break;
    case CavitationKind::kSmooth:
      sweeps = iterate<CavitationKind::kSmooth>(law, p_ref, tolerance, max_sweeps, field_scale);
      break;
  }
  unpack(p);
  return sweeps;
}

}  // namespace whirl
