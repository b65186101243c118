// Cavitation laws of the Reynolds film as a node-wise map used by both solvers.
//
// With A p = b the discrete Reynolds equation (A an M-matrix, reynolds_grid.h), p_c the
// cavitation pressure and p*_i = (b_i + sum_nb a_nb p_nb) / a_ii the value that solves
// node i's own equation given its neighbours:
//  - gumbel:   solve A p = b, clip p < p_c to p_c for the loads;
//  - reynolds: Swift-Stieber as the complementarity problem p >= p_c, w = A p - b >= 0,
//              (p - p_c) w = 0 (whose limit is the Reynolds condition p = p_c, dp/dn = 0);
//  - smooth:   p_i = G(p*_i) at every node, a C^2 cut-off: with y = p_c - p* and the ramp
//              t = min(y+ / (2 delta), 1),
//                G(p*) = p* + y+ - 2 delta t (1 - t^2 + t^3 / 2),  G'(p*) = 1 - t^2 (3 - 2 t),
//              i.e. G = p* above p_c, G = p_c - delta once p* <= p_c - 2 delta, and between
//              them G' falls from 1 to 0 along a smoothstep (G'' continuous, 0 at both
//              ends). 0 <= G' <= 1, so p - G(p*(p)) has a nonsingular Jacobian (an
//              M-matrix: the rows of A with their neighbour weights scaled by G') and by
//              the implicit function theorem the field and the loads are C^2 functions of
//              the film state. Pressures never go below p_c - delta, so as delta -> 0 the
//              law tends to Swift-Stieber (a cavitated node is held at the cavitation
//              pressure, its neighbours see the Reynolds condition). A polynomial, not a
//              root, so that an SOR sweep costs no more than for Swift-Stieber.
#pragma once

#include "io/case_spec.h"

namespace whirl {

// Convergence is judged against max|p - p_ambient|; a film at rest (concentric, no speed) has
// no pressure at all, so the scale is at least this, far below any film pressure (kPa-MPa).
inline constexpr double kPressureScaleFloor = 1.0;  // Pa

struct CavitationLaw {
  CavitationLaw(CavitationKind kind, double p_cav, double delta)
      : kind(kind), p_cav(p_cav), delta(delta),
        ramp_scale(delta > 0.0 ? 0.5 / delta : 0.0),
        c2(ramp_scale * ramp_scale),
        c3(c2 * 0.5 * ramp_scale) {}

  CavitationKind kind;
  double p_cav;  // Pa, absolute
  double delta;  // Pa, smooth cut-off depth (kSmooth only; the ramp is 2 delta wide)
  // 1/(2 delta), 1/(4 delta^2) and 1/(16 delta^3) for smooth_ramp() and smooth_value(), made
  // once: each of a sweep's row loops would otherwise start with dependent divisions.
  double ramp_scale, c2, c3;

  // Smooth law: G(p*), branch-free (selects only) so that the SOR row loop vectorizes. With
  // m = max(p*, p_c) = p* + y+ and u = 2 delta t = min(y+, 2 delta), seven vector operations
  // (max, subtract, min and four multiplies or fused multiply-adds; the SOR sweep of this
  // law is bound by them):
  //   G = m + u (u^2 (1/(4 delta^2) - u/(16 delta^3)) - 1).
  double smooth_value(double p_free) const {
    const double m = p_cav > p_free ? p_cav : p_free;  // NaN p* stays NaN
    const double yp = m - p_free;                      // y+, exactly
    const double w = 2.0 * delta;
    const double u = yp < w ? yp : w;
    return m + u * (u * u * (c2 - c3 * u) - 1.0);
  }
  // dG/dp* of the smooth law.
  double smooth_slope(double p_free) const {
    const double t = smooth_ramp(p_free);
    return 1.0 - t * t * (3.0 - 2.0 * t);
  }
  // t above; clamped before scaling (against 2 delta, not 1: GCC splits a clamp at a constant
  // into branches, which keeps the loop from vectorizing).
  double smooth_ramp(double p_free) const {
    const double y = p_cav - p_free;
    const double yp = y > 0.0 ? y : 0.0;
    const double w = 2.0 * delta;
    return (yp < w ? yp : w) * ramp_scale;
  }
};

}  // namespace whirl
