// ReynoldsGrid: the n_phi x n_x finite-difference grid of the Reynolds film (uniform in phi,
// or mapped to cluster at the thinnest film), its supply zones (cut cells) and the assembly
// of the discrete eq. (4) as a 5-point stencil.
//
// Grid: xi_j = j dxi, dxi = 2 pi / n_phi, periodic; phi_j = phi(xi_j) (below; the identity
// for the uniform grid); x_k = -L/2 + (k+1) dx, dx = L / (n_x + 1); p = p_ambient at
// x = +-L/2. Unknown i = j + n_phi k.
//
// Eq. (4), derived: a rigidly rotating surface moves its points along circles, so at
// the fixed angle phi its tangential speed is omega R(phi) (local radius) and its normal
// speed is zero; the gap then changes at fixed phi only because the surfaces' shapes
// move past (dh/dt, FilmGeometry: squeeze and profile rotation). The flux per unit width
// q = -h^3/(12 eta) dp/ds + h U / 2, U = omega_i R_i(phi) + omega_a R_a(phi), and mass
// conservation dh/dt + dq/ds + dq_x/dx = 0 with s = R phi give
//   (1/R^2) d/dphi(h^3 dp/dphi) + d/dx(h^3 dp/dx) = (6 eta / R) d(U h)/dphi + 12 eta dh/dt
//     = 6 eta [U dh/dphi + h (omega_i dR_i/dphi + omega_a dR_a/dphi)] / R + 12 eta dh/dt,
// which is eq. (4): its extra term h (omega_i R_i' + omega_a R_a') / R is the change of
// the surface speed along a profiled surface, O(c/R) against the wedge term. Implemented
// with R_a -> R (FilmSpec::radius) in the denominators (paper: "a reasonable value"),
// R_a(phi) = R + c_nom (+ the bore profile's c - c_nom), R_i(phi) = R (- the journal
// profile's c - c_nom); the right-hand side f is evaluated at the nodes from the closed-form
// h and dh/dphi.
//
// In the grid coordinate xi (d/dphi = (1/phi') d/dxi, phi' = dphi/dxi), eq. (4) times phi':
//   (1/R^2) d/dxi(h^3/phi' dp/dxi) + phi' d/dx(h^3 dp/dx) = phi' f.
// Left-hand side, conservative with h^3 and phi' at half nodes (h does not depend on x, no
// tilt):
//   (1/R^2) [h_e^3/phi'_e (p_E - p_P)/(a_e dxi) - h_w^3/phi'_w (p_P - p_W)/(a_w dxi)]
//           / ((a_e+a_w) dxi/2)
//   + phi'_P [h_P^3 (p_N - p_P)/(a_n dx)  - h_P^3 (p_P - p_S)/(a_s dx)]  / ((a_n+a_s) dx/2)
// with arm fractions a = 1 except where an arm meets a supply zone (or ends at x = +-L/2):
// there the arm ends at the zone boundary, a Dirichlet point at distance a dx (a = the
// fraction of the cut cell outside the zone), and h_e is taken at the arm's midpoint. For
// constant h (and phi' = 1) this is exactly the second-derivative formula of eqs. (5)-(6);
// it keeps the flux form, so the matrix stays an M-matrix (positive diagonal, nonpositive
// off-diagonal entries, diagonally dominant) for every h > 0, phi' > 0 and every cut, and
// it is symmetric (h_e^3/phi'_e is shared by the two rows of a face, phi'_P h_P^3 by a
// column's x-neighbours).
//
// Upwinding: the paper switches the convective term 3 h^2 dh/dphi dp/dphi of the expanded
// (non-conservative) operator to one-sided differences where its cell Peclet number
// Pe = 3 |dh/dphi| dphi / (2 h) exceeds 1, which is where central differences of the
// expanded form lose the M-matrix property. The flux form above contains that term
// through h_e^3 - h_w^3 and has nonnegative neighbour weights for any Pe, so no switch is
// needed and none is made (reynolds_grid_test checks the M-matrix property at Pe > 1).
// Nodes inside a zone (closed rectangle, phi taken modulo 2 pi) are Dirichlet nodes.
//
// Gap grid (PhiGridKind::kGap): at eccentricity ratio eps a uniform grid misses the
// pressure spike at the thinnest film, whose width in phi is ~ sqrt(2 (1 - eps)) (at
// eps = 0.999 a 48-point grid carries between a fifth and all of the load, depending on
// where the thinnest film falls among its nodes). The nodes follow the journal
// by the Moebius map of the unit circle
//   exp(i phi) = (exp(i xi) + b) / (1 + conj(b) exp(i xi)),  b = beta(eps^2) (e_y + i e_z) / c_nom,
//   phi' = (1 - |b|^2) / |1 + conj(b) exp(i xi)|^2,
// i.e. phi - theta = 2 atan(k tan((xi - theta) / 2)), k = (1 - |b|) / (1 + |b|), theta
// the direction of e: nodes cluster by k at theta and thin by 1/k opposite. With
// |b| = b_S = eps / (1 + sqrt(1 - eps^2)) it is Sommerfeld's substitution
// (k = sqrt((1 - eps)/(1 + eps)); Hamrock, Schmid & Jacobson, "Fundamentals of Fluid Film
// Lubrication", 2nd ed., 2004, Ch. 10), under which the circular film's 1/h is a
// first-degree trigonometric polynomial in xi. Bounded:
//   |b| = b_S / (1 + (b_S / b_max)^8)^(1/8),   b_max = (1 - k_min) / (1 + k_min),
// so that the widest spacing, opposite the thinnest film, stays <= dxi / k_min
// (kGapGridMinStretch). beta = |b| / eps depends on eps^2 only, so b, the nodes and the
// loads are analytic in e, also at e = 0 where the map is the identity; for a profile,
// eps is taken against the largest clearance c_nom (1 + a) (< 1 while the film is open)
// and the map centres on e's direction, not on the (jumping) argmin of h. The loads
// integrate with the weights phi'(xi_j) dxi (the periodic trapezoid rule in xi). Supply
// zones are not supported on the gap grid (their cut cells would change per state).
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <utility>
#include <vector>

#include "film/film_geometry.h"
#include "film/film_model.h"
#include "io/case_spec.h"

namespace whirl {

// Coefficients of row i: a_p p_i - a_e p_E - a_w p_W - a_n p_N - a_s p_S = b_i, natural
// order; neighbour weights of arms that end on a Dirichlet point are 0 (moved into b).
// Dirichlet nodes: a_p = 1, weights 0, b = the prescribed pressure. Scaled by 1/c_nom^3.
// repeats[k] != 0: row k (unknowns n_phi k ..) is bit for bit row k - 1, which the
// projected SOR's packing uses (empty: not known).
struct ReynoldsStencil {
  Eigen::VectorXd a_e, a_w, a_n, a_s, a_p, b;
  std::vector<char> repeats;
};

// Largest spacing of the gap grid over its mean spacing dxi is 1 / kGapGridMinStretch (at
// the thickest film), the smallest one kGapGridMinStretch: 0.1 resolves the pressure spike
// with 48 nodes to eps ~ 0.999 (film_reynolds_gap_grid_test) while the opposite, cavitated
// side keeps nodes 75 deg apart at most.
inline constexpr double kGapGridMinStretch = 0.1;

// The gap grid's map parameter b (above) for the eccentricity e / c_nom = (ey, ez) and the
// profile amplitude a (0 for a circular film).
std::complex<double> gap_map_parameter(double ey, double ez, double amplitude);

// Per-column film quantities of one state (phi_j), used for the loads as well.
struct ReynoldsColumns {
  // cos/sin of the node angle phi_j (the angle itself: ReynoldsGrid::node_angles(); the
  // solve and the loads do not need it, and on the gap grid it costs an atan2 per node).
  Eigen::VectorXd cos_phi, sin_phi;
  Eigen::VectorXd metric;       // phi'(xi_j) (1 on the uniform grid)
  Eigen::VectorXd metric_face;  // phi'(xi_{j+1/2})
  Eigen::VectorXd h;       // m
  Eigen::VectorXd dh;      // dh/dphi, m
  Eigen::VectorXd u_in;    // omega_i R_i(phi), m/s
  Eigen::VectorXd u_out;   // omega_a R_a(phi), m/s
  Eigen::VectorXd h_face;  // h at phi_{j+1/2}, m
  Eigen::VectorXd rhs;     // right-hand side of eq. (4) as written above, Pa m
  // Gap grid: cos/sin of this state's phi_{j+1/2}, and of lobes * phi at nodes and faces.
  Eigen::VectorXd cos_face, sin_face, cosl, sinl, cosl_face, sinl_face;
};

class ReynoldsGrid {
 public:
  enum Arm { kEast = 0, kWest = 1, kNorth = 2, kSouth = 3 };

  // Throws std::invalid_argument naming the field: n_phi even and >= 8, n_x >= 2, supply
  // zones with phi_from < phi_to <= phi_from + 2 pi, -L/2 <= x_from < x_to <= L/2 and a
  // pressure >= cavitation_pressure, no supply zones on the gap grid.
  ReynoldsGrid(const FilmSpec& spec, const FilmGeometry& geometry);

  int n_phi() const { return n_phi_; }
  int n_x() const { return n_x_; }
  // Number of nodes; in size_t so that the constructor can refuse a grid whose count overflows int.
  std::size_t size() const { return static_cast<std::size_t>(n_phi_) * static_cast<std::size_t>(n_x_); }
  bool is_gap_grid() const { return gap_; }
  // dxi: the node spacing of the uniform grid, the mean spacing of the gap grid.
  double dphi() const { return dphi_; }
  double dx() const { return dx_; }
  double phi_weight() const { return 1.0 / (radius_ * radius_ * dphi_ * dphi_); }  // 1/(R dxi)^2
  // xi_j: the node angle of the uniform grid; on the gap grid see ReynoldsColumns::phi.
  double phi(int j) const { return j * dphi_; }
  double x(int k) const;

  bool is_dirichlet(int i) const { return dirichlet_[i] != 0; }
  const std::vector<int>& dirichlet_nodes() const { return dirichlet_nodes_; }
  double dirichlet_value(int i) const { return value_[kEast][i]; }
  // Fraction of the arm's cell up to its end point (1 for a full arm) and whether the arm
  // ends on a Dirichlet point (zone boundary or axial end) rather than on the neighbour.
  double arm_fraction(Arm a, int i) const { return alpha_[a][i]; }
  bool arm_ends_on_boundary(Arm a, int i) const { return ends_[a][i] != 0; }

  // Film quantities at the node angles for state k (same formulas as FilmGeometry, with
  // the trigonometry cached on the uniform grid).
  void evaluate_columns(const FilmKinematics& k, ReynoldsColumns& c) const;
  // Node angles phi_j, rad (unwrapped: xi_j + a periodic shift) of the state of c, from its
  // cos/sin: the gap map shifts xi_j by 2 arg(w), |2 arg(w)| < pi (Re w > 0 for |b| < 1),
  // the angle of exp(i (phi_j - xi_j)).
  Eigen::VectorXd node_angles(const ReynoldsColumns& c) const;

  // Discrete eq. (4) at state k.
  void assemble(const FilmKinematics& k, const ReynoldsColumns& c, ReynoldsStencil& s) const;

  // Unknown -> neighbour unknown (periodic in phi; -1 beyond the axial ends).
  int neighbour(Arm a, int i) const;

  // True when the stencil of every state is mirror-symmetric about the mid-plane x = 0
  // (supply zones and their pressures mirrored; h never depends on x): the field is then
  // too (the discrete problem has one solution), and the projected SOR solves half of it.
  bool mirrored_in_x() const { return mirrored_; }

 private:
  // Row i (column j) of the stencil by the general formula (cut arms, arms ending on a
  // Dirichlet point, zone nodes); assemble() uses it for irregular_nodes_ only.
  void assemble_node(int i, int j, const FilmKinematics& k, const ReynoldsColumns& c,
                     ReynoldsStencil& s) const;
  // The constructor's steps: the trigonometry of the nodes and faces; the arms of every
  // node cut by the supply zones and ended by the axial ends; the nodes' classes.
  void tabulate_angles();
  void cut_arms(const FilmSpec& spec);
  void classify_nodes();
  bool check_mirror() const;

  const FilmGeometry& geometry_;
  int n_phi_, n_x_;
  double dphi_, dx_, length_, radius_, c_nom_, viscosity_;
  bool gap_ = false;
  bool profile_on_bore_ = false, profile_on_journal_ = false;
  int lobes_ = 0;
  double amplitude_ = 0.0, phase_ = 0.0;
  // cos/sin of xi_j and of xi_{j+1/2}; of lobes * xi at the same points (profiles).
  Eigen::VectorXd cos_n_, sin_n_, cos_f_, sin_f_, cosl_n_, sinl_n_, cosl_f_, sinl_f_;
  // Gap grid: node angles, metric and trigonometry of state k into c.
  void map_nodes(const FilmKinematics& k, ReynoldsColumns& c) const;
  std::vector<char> dirichlet_;
  std::vector<int> dirichlet_nodes_;
  std::array<std::vector<double>, 4> alpha_, value_;
  std::array<std::vector<char>, 4> ends_;
  // Midpoint angles of cut phi-arms (NaN for full arms): h^3 is evaluated there.
  std::vector<double> mid_east_, mid_west_;
  // 1 / (a (a + a_opposite) / 2) per arm and node: the cut-cell factor of each weight.
  std::array<std::vector<double>, 4> arm_scale_;
  // Nodes with four full arms whose only end point is the axial end x = +-L/2 (the rows next
  // to it, outside zones): (unknown, the arm, kNorth or kSouth), assembled as a regular row
  // with that arm's weight moved into b.
  std::vector<std::pair<int, Arm>> axial_end_nodes_;
  // The other nodes that are not interior nodes with four full arms: zone nodes, cut cells,
  // arms ending on a zone boundary; as (unknown, column).
  std::vector<std::pair<int, int>> irregular_nodes_;
  // ReynoldsStencil::repeats: rows k >= 1 such that neither k nor k - 1 holds such nodes.
  std::vector<char> repeats_;
  bool mirrored_ = false;
};

}  // namespace whirl
