// Grid, supply-zone cut cells and stencil assembly of the Reynolds film (reynolds_grid.h).
#include "film/reynolds_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace whirl {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Angle in [0, 2 pi).
double wrap_positive(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r;
}

bool angle_in_zone(double phi, const SupplyZoneSpec& z) {
  const double span = z.phi_to - z.phi_from;
  return span >= kTwoPi || wrap_positive(phi - z.phi_from) <= span;
}

bool x_in_zone(double x, const SupplyZoneSpec& z) { return x >= z.x_from && x <= z.x_to; }

void validate_zone(const FilmSpec& spec, std::size_t n, const SupplyZoneSpec& z) {
  auto fail = [&](const char* field, double value, const std::string& expected) {
    throw std::invalid_argument(fmt::format("film: supply[{}].{} = {:g}; expected {}", n,
                                            field, value, expected));
  };
  if (!std::isfinite(z.phi_from)) fail("phi_from", z.phi_from, "a finite angle");
  if (!(z.phi_to > z.phi_from && z.phi_to <= z.phi_from + kTwoPi)) {
    fail("phi_to", z.phi_to, fmt::format("phi_from < phi_to <= phi_from + 2 pi (phi_from = {:g})",
                                         z.phi_from));
  }
  const double half = 0.5 * spec.length;
  if (!(z.x_from >= -half && z.x_from < half)) {
    fail("x_from", z.x_from, fmt::format("-L/2 <= x_from < L/2 (L = {:g} m)", spec.length));
  }
  if (!(z.x_to > z.x_from && z.x_to <= half)) {
    fail("x_to", z.x_to, fmt::format("x_from < x_to <= L/2 (x_from = {:g}, L = {:g} m)",
                                     z.x_from, spec.length));
  }
  if (!(z.pressure >= spec.cavitation_pressure) || !std::isfinite(z.pressure)) {
    fail("pressure", z.pressure, fmt::format(">= the cavitation pressure {:g} Pa",
                                             spec.cavitation_pressure));
  }
}

}  // namespace

std::complex<double> gap_map_parameter(double ey, double ez, double amplitude) {
  const double g = 1.0 + amplitude;  // eps against the largest clearance
  const double eps2 = (ey * ey + ez * ez) / (g * g);
  // b_S / eps and b_S^2, functions of eps^2 (1 - eps^2 clamped: the film is open, eps < 1).
  const double beta_s = 1.0 / (g * (1.0 + std::sqrt(std::max(1.0 - eps2, 0.0))));
  const double b_s2 = beta_s * beta_s * (ey * ey + ez * ez);
  const double b_max = (1.0 - kGapGridMinStretch) / (1.0 + kGapGridMinStretch);
  const double r = b_s2 / (b_max * b_max);  // (b_S / b_max)^2
  const double cap = std::pow(1.0 + (r * r) * (r * r), -0.125);
  return beta_s * cap * std::complex<double>(ey, ez);
}

ReynoldsGrid::ReynoldsGrid(const FilmSpec& spec, const FilmGeometry& geometry)
    : geometry_(geometry),
      n_phi_(spec.n_phi),
      n_x_(spec.n_x),
      length_(spec.length),
      radius_(geometry.radius()),
      c_nom_(geometry.nominal_clearance()),
      viscosity_(spec.viscosity),
      gap_(spec.phi_grid == PhiGridKind::kGap) {
  if (spec.n_phi < 8 || spec.n_phi % 2 != 0) {
    throw std::invalid_argument(fmt::format(
        "film: n_phi = {}; expected an even number >= 8 (red-black ordering, periodic)",
        spec.n_phi));
  }
  if (spec.n_x < 2) {
    throw std::invalid_argument(fmt::format("film: n_x = {}; expected >= 2", spec.n_x));
  }
  if (size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument(fmt::format(
        "film: grid {} x {}; expected at most {} nodes (node indices are int)", spec.n_phi,
        spec.n_x, std::numeric_limits<int>::max()));
  }
  for (std::size_t n = 0; n < spec.supply.size(); ++n) validate_zone(spec, n, spec.supply[n]);
  if (gap_ && !spec.supply.empty()) {
    throw std::invalid_argument(fmt::format(
        "film: phi_grid = gap with {} supply zone(s); expected the uniform phi grid for a film "
        "with supply zones (the gap grid moves its nodes with the journal, the zones' cut "
        "cells would change with every state)",
        spec.supply.size()));
  }

  dphi_ = kTwoPi / n_phi_;
  dx_ = length_ / (n_x_ + 1);
  if (spec.profile && spec.profile->amplitude != 0.0) {
    profile_on_bore_ = spec.profile->surface == ProfileSurface::kBore;
    profile_on_journal_ = !profile_on_bore_;
    lobes_ = spec.profile->lobes;
    amplitude_ = spec.profile->amplitude;
    phase_ = spec.profile->phase;
  }
  tabulate_angles();
  cut_arms(spec);
  classify_nodes();
  mirrored_ = check_mirror();
}

void ReynoldsGrid::tabulate_angles() {
  cos_n_.resize(n_phi_);
  sin_n_.resize(n_phi_);
  cos_f_.resize(n_phi_);
  sin_f_.resize(n_phi_);
  cosl_n_.resize(n_phi_);
  sinl_n_.resize(n_phi_);
  cosl_f_.resize(n_phi_);
  sinl_f_.resize(n_phi_);
  for (int j = 0; j < n_phi_; ++j) {
    const double pn = phi(j), pf = phi(j) + 0.5 * dphi_;
    cos_n_[j] = std::cos(pn);
    sin_n_[j] = std::sin(pn);
    cos_f_[j] = std::cos(pf);
    sin_f_[j] = std::sin(pf);
    cosl_n_[j] = std::cos(lobes_ * pn);
    sinl_n_[j] = std::sin(lobes_ * pn);
    cosl_f_[j] = std::cos(lobes_ * pf);
    sinl_f_[j] = std::sin(lobes_ * pf);
  }
}

void ReynoldsGrid::cut_arms(const FilmSpec& spec) {
  const int n = static_cast<int>(size());
  dirichlet_.assign(n, 0);
  for (auto& a : alpha_) a.assign(n, 1.0);
  for (auto& v : value_) v.assign(n, 0.0);
  for (auto& e : ends_) e.assign(n, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mid_east_.assign(n, nan);
  mid_west_.assign(n, nan);
  for (int k = 0; k < n_x_; ++k) {
    for (int j = 0; j < n_phi_; ++j) {
      const int i = j + n_phi_ * k;
      const double p = phi(j), xk = x(k);
      bool inside = false;
      for (const SupplyZoneSpec& z : spec.supply) {
        if (angle_in_zone(p, z) && x_in_zone(xk, z)) {
          dirichlet_[i] = 1;
          value_[kEast][i] = z.pressure;
          dirichlet_nodes_.push_back(i);
          inside = true;
          break;
        }
      }
      if (inside) continue;
      // Distance along each arm to its end point: the neighbour, an axial end, or the
      // nearest zone boundary the arm enters (then a Dirichlet point, eqs. (5)-(6)).
      std::array<double, 4> dist = {dphi_, dphi_, dx_, dx_};
      if (k == n_x_ - 1) {
        ends_[kNorth][i] = 1;
        value_[kNorth][i] = spec.ambient_pressure;
      }
      if (k == 0) {
        ends_[kSouth][i] = 1;
        value_[kSouth][i] = spec.ambient_pressure;
      }
      auto hit = [&](Arm a, double d, double pressure, double full) {
        if (d > 0.0 && d <= full && (d < dist[a] || !ends_[a][i])) {
          dist[a] = d;
          ends_[a][i] = 1;
          value_[a][i] = pressure;
        }
      };
      for (const SupplyZoneSpec& z : spec.supply) {
        if (x_in_zone(xk, z)) {
          hit(kEast, wrap_positive(z.phi_from - p), z.pressure, dphi_);
          hit(kWest, wrap_positive(p - z.phi_to), z.pressure, dphi_);
        }
        if (angle_in_zone(p, z)) {
          hit(kNorth, z.x_from - xk, z.pressure, dx_);
          hit(kSouth, xk - z.x_to, z.pressure, dx_);
        }
      }
      alpha_[kEast][i] = dist[kEast] / dphi_;
      alpha_[kWest][i] = dist[kWest] / dphi_;
      alpha_[kNorth][i] = dist[kNorth] / dx_;
      alpha_[kSouth][i] = dist[kSouth] / dx_;
      if (alpha_[kEast][i] != 1.0) mid_east_[i] = p + 0.5 * dist[kEast];
      if (alpha_[kWest][i] != 1.0) mid_west_[i] = p - 0.5 * dist[kWest];
    }
  }
}

void ReynoldsGrid::classify_nodes() {
  const int n = static_cast<int>(size());
  for (auto& a : arm_scale_) a.assign(n, 1.0);
  for (int i = 0; i < n; ++i) {
    if (dirichlet_[i]) {
      irregular_nodes_.push_back({i, i % n_phi_});
      continue;
    }
    // Eqs. (5)-(6): an arm of fraction a over the cell width (a + a_opposite) / 2.
    const double ae = alpha_[kEast][i], aw = alpha_[kWest][i];
    const double an = alpha_[kNorth][i], as = alpha_[kSouth][i];
    arm_scale_[kEast][i] = 1.0 / (ae * 0.5 * (ae + aw));
    arm_scale_[kWest][i] = 1.0 / (aw * 0.5 * (ae + aw));
    arm_scale_[kNorth][i] = 1.0 / (an * 0.5 * (an + as));
    arm_scale_[kSouth][i] = 1.0 / (as * 0.5 * (an + as));
    bool full = true;
    for (int a = 0; a < 4; ++a) full = full && alpha_[a][i] == 1.0;
    const int k = i / n_phi_;
    const bool north = ends_[kNorth][i] != 0, south = ends_[kSouth][i] != 0;
    const bool axial_north = north && k == n_x_ - 1, axial_south = south && k == 0;
    if (!full || ends_[kEast][i] || ends_[kWest][i] || (north && !axial_north) ||
        (south && !axial_south)) {
      irregular_nodes_.push_back({i, i % n_phi_});
    } else if (axial_north || axial_south) {
      axial_end_nodes_.push_back({i, axial_north ? kNorth : kSouth});
    }
  }
  std::vector<char> plain(n_x_, 1);  // row without the nodes assemble() treats apart
  for (const auto& [i, arm] : axial_end_nodes_) plain[i / n_phi_] = 0;
  for (const auto& [i, j] : irregular_nodes_) plain[i / n_phi_] = 0;
  repeats_.assign(n_x_, 0);
  for (int k = 1; k < n_x_; ++k) repeats_[k] = plain[k] && plain[k - 1];
}

// Row k against row n_x - 1 - k, node by node: the same zone nodes and values, the same
// phi arms, and the north arm of one as the south arm of the other. Within 1e-12 of the
// values: mirrored zones' cut distances differ in the last bits.
bool ReynoldsGrid::check_mirror() const {
  const auto close = [](double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)});
  };
  for (int k = 0; k < (n_x_ + 1) / 2; ++k) {
    for (int j = 0; j < n_phi_; ++j) {
      const int i = j + n_phi_ * k, m = j + n_phi_ * (n_x_ - 1 - k);
      if (dirichlet_[i] != dirichlet_[m] || !close(value_[kEast][i], value_[kEast][m])) {
        return false;
      }
      if (dirichlet_[i]) continue;
      const bool same =
          ends_[kEast][i] == ends_[kEast][m] && ends_[kWest][i] == ends_[kWest][m] &&
          ends_[kNorth][i] == ends_[kSouth][m] && ends_[kSouth][i] == ends_[kNorth][m] &&
          close(alpha_[kEast][i], alpha_[kEast][m]) && close(alpha_[kWest][i], alpha_[kWest][m]) &&
          close(alpha_[kNorth][i], alpha_[kSouth][m]) &&
          close(alpha_[kSouth][i], alpha_[kNorth][m]) &&
          close(value_[kWest][i], value_[kWest][m]) &&
          close(value_[kNorth][i], value_[kSouth][m]) &&
          close(value_[kSouth][i], value_[kNorth][m]) && close(mid_east_[i], mid_east_[m]) &&
          close(mid_west_[i], mid_west_[m]);
      if (!same) return false;
    }
  }
  return true;
}

double ReynoldsGrid::x(int k) const { return -0.5 * length_ + (k + 1) * dx_; }

int ReynoldsGrid::neighbour(Arm a, int i) const {
  const int j = i % n_phi_, k = i / n_phi_;
  switch (a) {
    case kEast:
      return (j + 1) % n_phi_ + n_phi_ * k;
    case kWest:
      return (j + n_phi_ - 1) % n_phi_ + n_phi_ * k;
    case kNorth:
      return k + 1 < n_x_ ? i + n_phi_ : -1;
    case kSouth:
      return k > 0 ? i - n_phi_ : -1;
  }
  return -1;
}

void ReynoldsGrid::map_nodes(const FilmKinematics& k, ReynoldsColumns& c) const {
  const std::complex<double> b = gap_map_parameter(
      k.eccentricity.x() / c_nom_, k.eccentricity.y() / c_nom_, amplitude_);
  const double scale = 1.0 - std::norm(b);
  auto map = [&](double cx, double sx, double& cp, double& sp) {
    // exp(i phi) = z w / conj(w), w = 1 + b conj(z); phi' = (1 - |b|^2) / |w|^2.
    const std::complex<double> z(cx, sx), w = 1.0 + b * std::conj(z);
    const double w2 = std::norm(w);
    const std::complex<double> zeta = z * w * w / w2;
    cp = zeta.real();
    sp = zeta.imag();
    return scale / w2;
  };
  auto lobes = [&](double cp, double sp, double& cl, double& sl) {
    std::complex<double> zn(1.0, 0.0);
    const std::complex<double> z(cp, sp);
    for (int n = 0; n < lobes_; ++n) zn *= z;
    cl = zn.real();
    sl = zn.imag();
  };
  for (int j = 0; j < n_phi_; ++j) {
    c.metric[j] = map(cos_n_[j], sin_n_[j], c.cos_phi[j], c.sin_phi[j]);
    c.metric_face[j] = map(cos_f_[j], sin_f_[j], c.cos_face[j], c.sin_face[j]);
    if (lobes_ > 0) {
      lobes(c.cos_phi[j], c.sin_phi[j], c.cosl[j], c.sinl[j]);
      lobes(c.cos_face[j], c.sin_face[j], c.cosl_face[j], c.sinl_face[j]);
    }
  }
}

void ReynoldsGrid::evaluate_columns(const FilmKinematics& k, ReynoldsColumns& c) const {
  for (auto* v : {&c.cos_phi, &c.sin_phi, &c.metric, &c.metric_face, &c.h, &c.dh,
                  &c.u_in, &c.u_out, &c.h_face, &c.rhs}) {
    v->resize(n_phi_);
  }
  // Trigonometry of the nodes and faces: cached on the uniform grid, per state on the gap grid.
  const double *cosn = cos_n_.data(), *sinn = sin_n_.data(), *cosf = cos_f_.data(),
               *sinf = sin_f_.data();
  const double *cosln = cosl_n_.data(), *sinln = sinl_n_.data(), *coslf = cosl_f_.data(),
               *sinlf = sinl_f_.data();
  if (gap_) {
    for (auto* v : {&c.cos_face, &c.sin_face, &c.cosl, &c.sinl, &c.cosl_face, &c.sinl_face}) {
      v->resize(n_phi_);
    }
    map_nodes(k, c);
    cosn = c.cos_phi.data();
    sinn = c.sin_phi.data();
    cosf = c.cos_face.data();
    sinf = c.sin_face.data();
    cosln = c.cosl.data();
    sinln = c.sinl.data();
    coslf = c.cosl_face.data();
    sinlf = c.sinl_face.data();
  } else {
    c.cos_phi = cos_n_;
    c.sin_phi = sin_n_;
    c.metric.setOnes();
    c.metric_face.setOnes();
  }
  const double ey = k.eccentricity.x(), ez = k.eccentricity.y();
  const double vy = k.eccentricity_rate.x(), vz = k.eccentricity_rate.y();
  const double wi = k.omega_inner, wa = k.omega_outer;
  const bool profiled = profile_on_bore_ || profile_on_journal_;
  // c(phi - theta_s) = c_nom (1 + a cos(n phi - psi)), psi = n (theta_s + phi0), by the
  // angle-addition formulas on cos/sin(n phi).
  const double psi = profiled ? lobes_ * (geometry_.profile_angle(k) + phase_) : 0.0;
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  const double omega_s = profiled ? geometry_.profile_speed(k) : 0.0;
  const double ca = c_nom_ * amplitude_;
  for (int j = 0; j < n_phi_; ++j) {
    double cl = c_nom_, dcl = 0.0, cl_f = c_nom_;
    if (profiled) {
      const double cs = cosln[j] * cpsi + sinln[j] * spsi;  // cos(n phi - psi)
      const double sn = sinln[j] * cpsi - cosln[j] * spsi;  // sin(n phi - psi)
      cl = c_nom_ + ca * cs;
      dcl = -ca * lobes_ * sn;
      cl_f = c_nom_ + ca * (coslf[j] * cpsi + sinlf[j] * spsi);
    }
    const double h = cl - ey * cosn[j] - ez * sinn[j];
    const double dh = dcl + ey * sinn[j] - ez * cosn[j];
    const double rate = -dcl * omega_s - vy * cosn[j] - vz * sinn[j];
    const double r_in = radius_ - (profile_on_journal_ ? cl - c_nom_ : 0.0);
    const double r_out = radius_ + c_nom_ + (profile_on_bore_ ? cl - c_nom_ : 0.0);
    const double du = (profile_on_bore_ ? wa * dcl : 0.0) - (profile_on_journal_ ? wi * dcl : 0.0);
    c.h[j] = h;
    c.dh[j] = dh;
    c.u_in[j] = wi * r_in;
    c.u_out[j] = wa * r_out;
    c.h_face[j] = cl_f - ey * cosf[j] - ez * sinf[j];
    c.rhs[j] = 6.0 * viscosity_ * ((c.u_in[j] + c.u_out[j]) * dh + h * du) / radius_ +
               12.0 * viscosity_ * rate;
  }
}

Eigen::VectorXd ReynoldsGrid::node_angles(const ReynoldsColumns& c) const {
  Eigen::VectorXd out(n_phi_);
  for (int j = 0; j < n_phi_; ++j) {
    // sin and cos of phi_j - xi_j: exactly 0 and 1 at b = 0 (cos/sin_phi = cos/sin_n_).
    const double sd = c.sin_phi[j] * cos_n_[j] - c.cos_phi[j] * sin_n_[j];
    const double cd = c.cos_phi[j] * cos_n_[j] + c.sin_phi[j] * sin_n_[j];
    out[j] = gap_ ? phi(j) + std::atan2(sd, cd) : phi(j);
  }
  return out;
}

void ReynoldsGrid::assemble(const FilmKinematics& k, const ReynoldsColumns& c,
                            ReynoldsStencil& s) const {
  const int n = static_cast<int>(size());
  s.a_e.resize(n);
  s.a_w.resize(n);
  s.a_n.resize(n);
  s.a_s.resize(n);
  s.a_p.resize(n);
  s.b.resize(n);
  const double inv_c3 = 1.0 / (c_nom_ * c_nom_ * c_nom_);
  const double gphi = 1.0 / (radius_ * radius_ * dphi_ * dphi_);
  const double gx = 1.0 / (dx_ * dx_);
  // Full arms (a = 1) everywhere first: h does not depend on x, so every row is the same.
  for (int j = 0; j < n_phi_; ++j) {
    const int jw = j > 0 ? j - 1 : n_phi_ - 1;
    const double he = c.h_face[j], hw = c.h_face[jw], h = c.h[j], m = c.metric[j];
    const double we = he * he * he * inv_c3 * gphi / c.metric_face[j];
    const double ww = hw * hw * hw * inv_c3 * gphi / c.metric_face[jw];
    const double wx = m * h * h * h * inv_c3 * gx;
    s.a_e[j] = we;
    s.a_w[j] = ww;
    s.a_n[j] = wx;
    s.a_s[j] = wx;
    s.a_p[j] = we + ww + wx + wx;
    s.b[j] = -m * c.rhs[j] * inv_c3;
  }
  // Rows 1 .. n_x - 1 as copies of row 0, by doubling: a few long copies (memcpy's vector
  // code) instead of a short baseline-SSE2 copy per row and array.
  for (auto* v : {&s.a_e, &s.a_w, &s.a_n, &s.a_s, &s.a_p, &s.b}) {
    double* d = v->data();
    for (int done = n_phi_; done < n;) {
      const int len = std::min(done, n - done);
      std::copy_n(d, len, d + done);
      done += len;
    }
  }
  // Then the rows next to the axial ends (eq. (6), the end point's pressure moved into b;
  // assemble_node() would give the same weights up to rounding, arm_scale_ = 1), the cut
  // cells and the zones.
  for (const auto& [i, arm] : axial_end_nodes_) {
    Eigen::VectorXd& a = arm == kNorth ? s.a_n : s.a_s;
    s.b[i] += a[i] * value_[arm][i];
    a[i] = 0.0;
  }
  for (const auto& [i, j] : irregular_nodes_) assemble_node(i, j, k, c, s);
  s.repeats = repeats_;
}

void ReynoldsGrid::assemble_node(int i, int j, const FilmKinematics& k,
                                 const ReynoldsColumns& c, ReynoldsStencil& s) const {
  if (dirichlet_[i]) {
    s.a_e[i] = s.a_w[i] = s.a_n[i] = s.a_s[i] = 0.0;
    s.a_p[i] = 1.0;
    s.b[i] = value_[kEast][i];
    return;
  }
  const double inv_c3 = 1.0 / (c_nom_ * c_nom_ * c_nom_);
  const double gphi = 1.0 / (radius_ * radius_ * dphi_ * dphi_);
  const double gx = 1.0 / (dx_ * dx_);
  auto cube = [inv_c3](double h) { return h * h * h * inv_c3; };
  // Cut arms (supply zones) exist on the uniform grid only, where phi' = 1.
  const int jw = j > 0 ? j - 1 : n_phi_ - 1;
  double h3e = cube(c.h_face[j]) / c.metric_face[j];
  double h3w = cube(c.h_face[jw]) / c.metric_face[jw];
  if (!std::isnan(mid_east_[i])) h3e = cube(geometry_.thickness(mid_east_[i], k));
  if (!std::isnan(mid_west_[i])) h3w = cube(geometry_.thickness(mid_west_[i], k));
  const double h3 = c.metric[j] * cube(c.h[j]);
  double we = h3e * gphi * arm_scale_[kEast][i];
  double ww = h3w * gphi * arm_scale_[kWest][i];
  double wn = h3 * gx * arm_scale_[kNorth][i];
  double ws = h3 * gx * arm_scale_[kSouth][i];
  s.a_p[i] = we + ww + wn + ws;
  double b = -c.metric[j] * c.rhs[j] * inv_c3;
  if (ends_[kEast][i]) { b += we * value_[kEast][i]; we = 0.0; }
  if (ends_[kWest][i]) { b += ww * value_[kWest][i]; ww = 0.0; }
  if (ends_[kNorth][i]) { b += wn * value_[kNorth][i]; wn = 0.0; }
  if (ends_[kSouth][i]) { b += ws * value_[kSouth][i]; ws = 0.0; }
  s.a_e[i] = we;
  s.a_w[i] = ww;
  s.a_n[i] = wn;
  s.a_s[i] = ws;
  s.b[i] = b;
}

}  // namespace whirl
