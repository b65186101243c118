// The first Lyapunov coefficient of a rigid journal in one short pi-film bearing at its Hopf
// onset, from the closed-form film forces and the normal-form formula, for the type check of
// tests/verify/cycles_rigid_rotor_test.cc: independent of whirl's films and shooting.
//
// Forces (Ocvirk short bearing, dynamic, pi-film): h = c - x cos(phi) - y sin(phi),
// p = 3 eta g / h^3 (z^2 - L^2/4) with g = omega dh/dphi + 2 dh/dt, kept where p >= 0 (g <= 0,
// an interval of length pi); F = eta R L^3 / 2 * int_{g<0} g / h^3 (cos, sin) dphi.
// Normal form (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., 2004, eq. 3.21):
// l1 = Re(<p, C(q,q,qb)> - 2 <p, B(q, A^-1 B(q,qb))> + <p, B(qb, (2 i w - A)^-1 B(q,q))>) / (2 w),
// A q = i w q, A^T p = -i w p, <p, q> = 1; l1 < 0 supercritical, l1 > 0 subcritical.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>

#include "support/short_bearing_stability.h"

namespace whirl::test {

// The journal's motion in units of the clearance and of 1/omega: state (x, y, vx, vy)/c.
struct ShortBearingJournal {
  ShortBearingGeometry g;
  double mass = 1.0, omega = 1.0;  // kg, rad/s

  // Film force on the journal / (m c omega^2) at the dimensionless state.
  Eigen::Vector2d force(const Eigen::Vector4d& s) const {
    const double a = s(0) - 2 * s(3), b = -s(1) - 2 * s(2);  // g / (c omega) = a sin + b cos
    const double start = std::numbers::pi - std::atan2(b, a);
    constexpr int kPanels = 200;
    const double gauss[2] = {-std::sqrt(3.0 / 5.0), std::sqrt(3.0 / 5.0)};
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    const double width = std::numbers::pi / kPanels;
    const auto add = [&](double phi, double weight) {
      const double h = 1 - s(0) * std::cos(phi) - s(1) * std::sin(phi);
      const double gg = a * std::sin(phi) + b * std::cos(phi);
      f += weight * gg / (h * h * h) * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    };
    for (int k = 0; k < kPanels; ++k) {  // 3-point Gauss-Legendre per panel
      const double mid = start + (k + 0.5) * width, half = 0.5 * width;
      add(mid + gauss[0] * half, half * 5.0 / 9.0);
      add(mid, half * 8.0 / 9.0);
      add(mid + gauss[1] * half, half * 5.0 / 9.0);
    }
    const double scale = g.viscosity * g.radius * std::pow(g.length, 3) / (2 * g.clearance * g.clearance);
    return f * scale / (mass * omega * g.clearance);  // eta R L^3 omega / (2 c^2) over m c omega^2
  }

  // d(state)/d(omega t) with gravity -y.
  Eigen::Vector4d rate(const Eigen::Vector4d& s) const {
    const Eigen::Vector2d f = force(s);
    return {s(2), s(3), f(0), f(1) - kGravity / (g.clearance * omega * omega)};
  }
};

// Static equilibrium (velocities zero) by Newton from eps along the load's perpendicular.
inline Eigen::Vector4d journal_equilibrium(const ShortBearingJournal& j) {
  const double eps = static_eccentricity(j.g, j.omega, j.mass * kGravity);
  const double psi = std::atan(std::numbers::pi * std::sqrt(1 - eps * eps) / (4 * eps));
  Eigen::Vector4d s(eps * std::sin(psi), -eps * std::cos(psi), 0, 0);
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix2d jac;
    const double h = 1e-7;
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector4d p = s, m = s;
      p(c) += h;
      m(c) -= h;
      jac.col(c) = (j.rate(p) - j.rate(m)).tail<2>() / (2 * h);
    }
    const Eigen::Vector2d step = jac.partialPivLu().solve(Eigen::Vector2d(-j.rate(s).tail<2>()));
    s.head<2>() += step;
    if (step.norm() < 1e-14) break;
  }
  return s;
}

inline double first_lyapunov_coefficient(const ShortBearingJournal& j) {
  using C = std::complex<double>;
  const Eigen::Vector4d x0 = journal_equilibrium(j);
  const auto f = [&](const Eigen::Vector4d& d) { return j.rate(x0 + d); };
  Eigen::Matrix4d a;
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e(c) = 1e-6;
    a.col(c) = (f(e) - f(-e)) / 2e-6;
  }
  const double h = 2e-3;  // of the clearance: truncation h^2 against round-off 1e-16 / h^3
  const auto b_real = [&](const Eigen::Vector4d& u, const Eigen::Vector4d& v) -> Eigen::Vector4d {
    return (f(h * (u + v)) - f(h * (u - v)) - f(-h * (u - v)) + f(-h * (u + v))) / (4 * h * h);
  };
  const auto cubic = [&](const Eigen::Vector4d& u) -> Eigen::Vector4d {
    return (f(2 * h * u) - 2 * f(h * u) + 2 * f(-h * u) - f(-2 * h * u)) / (2 * h * h * h);
  };
  using V = Eigen::Vector4cd;
  const auto b = [&](const V& u, const V& v) -> V {
    const Eigen::Vector4d ur = u.real(), ui = u.imag(), vr = v.real(), vi = v.imag();
    return (b_real(ur, vr) - b_real(ui, vi)).cast<C>() + C(0, 1) * (b_real(ur, vi) + b_real(ui, vr)).cast<C>();
  };
  // The critical pair: Re lambda ~ 0 at the onset; its member with Im lambda > 0.
  Eigen::EigenSolver<Eigen::Matrix4d> es(a);
  int k = -1;
  for (int i = 0; i < 4; ++i)
    if (es.eigenvalues()(i).imag() > 0 && (k < 0 || std::abs(es.eigenvalues()(i).real()) < std::abs(es.eigenvalues()(k).real())))
      k = i;
  const double w = es.eigenvalues()(k).imag();
  V q = es.eigenvectors().col(k);
  q /= q.norm();
  Eigen::EigenSolver<Eigen::Matrix4d> adj(a.transpose());
  int m = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(adj.eigenvalues()(i) - C(0, -w)) < std::abs(adj.eigenvalues()(m) - C(0, -w))) m = i;
  V p = adj.eigenvectors().col(m);
  p /= std::conj(p.dot(q));  // Eigen's dot conjugates its left side: <p, q> = p^H q = 1
  const Eigen::Vector4d qr = q.real(), qi = q.imag();
  const Eigen::Vector4d aab = (cubic(qr + qi) - cubic(qr - qi) - 2 * cubic(qi)) / 6.0;
  const Eigen::Vector4d abb = (cubic(qr + qi) + cubic(qr - qi) - 2 * cubic(qr)) / 6.0;
  const V c_qqqb = (cubic(qr) + abb).cast<C>() + C(0, 1) * (aab + cubic(qi)).cast<C>();
  const Eigen::Matrix4cd ac = a.cast<C>();
  const V r1 = ac.partialPivLu().solve(b(q, q.conjugate()));
  const V r2 = (C(0, 2 * w) * Eigen::Matrix4cd::Identity() - ac).partialPivLu().solve(b(q, q));
  return (p.dot(c_qqqb) - 2.0 * p.dot(b(q, r1)) + p.dot(b(q.conjugate(), r2))).real() / (2 * w);
}

}  // namespace whirl::test
