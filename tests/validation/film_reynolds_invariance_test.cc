// Reynolds film invariances and physical signs: rotating the eccentricity rotates the
// force; a lobed bore on a rotating ring gives the forces of the same problem in the
// ring's co-rotating frame; a zero-amplitude profile is the circular film; supply zones
// (a zone at the pressure the film already has changes nothing to first order in its
// width; the force is continuous as a zone edge slides across grid lines); squeeze
// toward the bore is resisted.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "film/reynolds_film.h"
#include "support/reynolds_film_case.h"

namespace whirl::test {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

FilmLoads loads(const FilmSpec& s, const FilmKinematics& k) {
  auto film = make_reynolds_film(s);
  auto ws = film->make_workspace();
  return film->compute(k, *ws);
}

// The grid is invariant under rotations by multiples of dphi, so the discrete force must
// rotate exactly, up to the solver's error (default tolerance 1e-8 of the pressure scale,
// a few times that after SOR's update-based test).
TEST(FilmReynoldsInvariance, RotatingTheEccentricityRotatesTheForce) {
  const FilmSpec s = reynolds_film(0.5, 48, 12, CavitationKind::kReynolds);
  const double dphi = 2 * kPi / s.n_phi;
  const FilmKinematics k0 = displaced(s, 0.6, 0.0, 1000.0);
  const Eigen::Vector2d f0 = loads(s, k0).force_on_inner;
  for (int steps : {1, 7, 24, 31}) {
    const FilmKinematics k = displaced(s, 0.6, steps * dphi, 1000.0);
    const Eigen::Vector2d f = loads(s, k).force_on_inner;
    EXPECT_LT((f - rotation(steps * dphi) * f0).norm(), 1e-6 * f0.norm()) << steps;
  }
}

// Lab frame: 3-lobe bore on a ring at angle theta, speed omega_r; journal at omega_j.
// Ring frame: bore at rest, journal at omega_j - omega_r, e' = Rot(-theta) e and
// e_dot' = Rot(-theta)(e_dot - omega_r z x e). With eq. (4)'s surface speeds at the local
// radii the two differ only by O(c/R) terms (the thin-film model's own order; see
// reynolds_grid.h): the difference must be below 3 c/R and shrink tenfold with c/R.
double frame_difference(double radius_scale) {
  FilmSpec s = reynolds_film(0.5, 48, 12, CavitationKind::kReynolds);
  s.radius *= radius_scale;
  s.length *= radius_scale;
  s.profile = ProfileSpec{3, 0.3, 0.2, ProfileSurface::kBore};
  const double dphi = 2 * kPi / s.n_phi;
  const double omega_j = 1000.0 / radius_scale, omega_r = 400.0 / radius_scale;
  const double theta = 5 * dphi;  // grid-aligned, so both frames sample the same points
  FilmKinematics lab;
  lab.eccentricity = 0.4 * s.clearance * Eigen::Vector2d(std::cos(1.0), std::sin(1.0));
  lab.eccentricity_rate = 0.05 * s.clearance * omega_j * Eigen::Vector2d(0.3, -0.8);
  lab.omega_inner = omega_j;
  lab.omega_outer = omega_r;
  lab.angle_outer = theta;
  FilmKinematics ring;
  const Eigen::Matrix2d back = rotation(-theta);
  const Eigen::Vector2d z_cross_e(-lab.eccentricity.y(), lab.eccentricity.x());
  ring.eccentricity = back * lab.eccentricity;
  ring.eccentricity_rate = back * (lab.eccentricity_rate - omega_r * z_cross_e);
  ring.omega_inner = omega_j - omega_r;
  const Eigen::Vector2d f_lab = loads(s, lab).force_on_inner;
  const Eigen::Vector2d f_ring = rotation(theta) * loads(s, ring).force_on_inner;
  return (f_lab - f_ring).norm() / f_lab.norm();
}

TEST(FilmReynoldsInvariance, RotatingLobedRingEqualsCoRotatingFrame) {
  const double d1 = frame_difference(1.0);    // c/R = 1e-3
  const double d2 = frame_difference(10.0);   // c/R = 1e-4
  std::cout << "lab vs ring frame: " << d1 << " at c/R 1e-3, " << d2 << " at 1e-4\n";
  EXPECT_LT(d1, 3e-3);
  EXPECT_LT(d2, 0.2 * d1);
}

// With amplitude 0, R_i' = R_a' = 0 and the profile's rotation drops out: eq. (4) is
// eq. (3); and the profile's effect vanishes continuously with the amplitude.
TEST(FilmReynoldsInvariance, ZeroAmplitudeProfileIsTheCircularFilm) {
  FilmSpec circular = reynolds_film(0.5, 48, 12, CavitationKind::kReynolds);
  FilmKinematics k = displaced(circular, 0.5, 0.4, 1000.0);
  k.omega_outer = 300.0;
  k.angle_outer = 0.7;
  const Eigen::Vector2d f0 = loads(circular, k).force_on_inner;
  FilmSpec profiled = circular;
  profiled.profile = ProfileSpec{3, 0.0, 0.3, ProfileSurface::kBore};
  EXPECT_LT((loads(profiled, k).force_on_inner - f0).norm(), 1e-12 * f0.norm());
  profiled.profile->amplitude = 1e-7;
  EXPECT_LT((loads(profiled, k).force_on_inner - f0).norm(), 1e-5 * f0.norm());
}

// Full film (nothing cavitates) with the line of centres on a grid line: the field minus
// the ambient pressure is antisymmetric about it, so p = p_ambient on the axial lines
// phi = phi_e and phi_e + pi. A zone of width w at ambient pressure centred on such a line
// pins pressures the film already has there; it can change the field only through p's
// variation across its width, so the relative force change must be O(w dp/dphi / p) --
// below w / dphi here, and tenfold smaller for a zone ten times thinner.
TEST(FilmReynoldsInvariance, AmbientZoneOnTheAmbientLineChangesNothing) {
  FilmSpec s = reynolds_film(0.5, 48, 12, CavitationKind::kGumbel);
  s.ambient_pressure = 1e9;
  const double dphi = 2 * kPi / s.n_phi;
  const FilmKinematics k = displaced(s, 0.5, 6 * dphi, 300.0);
  const Eigen::Vector2d f0 = loads(s, k).force_on_inner;
  double change[2];
  for (int n = 0; n < 2; ++n) {
    const double w = (n == 0 ? 0.01 : 0.001) * dphi;
    FilmSpec z = s;
    z.supply = {SupplyZoneSpec{6 * dphi - 0.5 * w, 6 * dphi + 0.5 * w, -0.2 * s.length,
                               0.2 * s.length, s.ambient_pressure}};
    change[n] = (loads(z, k).force_on_inner - f0).norm() / f0.norm();
  }
  std::cout << "ambient zone: relative force change " << change[0] << " (w = dphi/100), "
            << change[1] << " (w = dphi/1000)\n";
  EXPECT_LT(change[0], 0.01);
  EXPECT_LT(change[1], 0.2 * change[0]);
}

// A 2 bar inlet slides across grid lines in steps of 1/20 of a cell.
// Edges: with the cut-cell stencil the force is continuous in the position of an edge
// that meets the grid lines at right angles: a zone spanning the whole length (phi edge
// sliding) or the whole circumference (x edge sliding) has no corners, and no step may
// change the force by more than 3x the mean step change.
// Corners: where a rectangle's edge crosses a grid line, the nodes along the crossed line
// switch between the zone and the outside, which moves the Dirichlet points of their
// neighbours' arms along the other direction by up to a cell: the 5-point stencil leaves
// a jump there, local to the corner cells. It is bounded here by 0.2 % of the force
// (measured ~0.08 % at 48 x 12) and shrinks with the grid.
struct Sweep {
  double worst = 0.0, mean = 0.0, force = 0.0;
};

Sweep sweep_edge(const FilmSpec& s, const FilmKinematics& k, bool phi_edge, bool corners) {
  const double dphi = 2 * kPi / s.n_phi, dx = s.length / (s.n_x + 1);
  const int steps = 40;
  std::vector<Eigen::Vector2d> f;
  for (int n = 0; n <= steps; ++n) {
    SupplyZoneSpec z{2.0, 2.0 + 6 * dphi, -0.5 * s.length, 0.5 * s.length, 2e5};
    if (!phi_edge && !corners) z.phi_to = z.phi_from + 2 * kPi;
    if (corners) z.x_to = 0.3 * s.length;
    if (phi_edge) z.phi_from += n * dphi / 20;
    if (!phi_edge || corners) z.x_from = -0.3 * s.length + (phi_edge ? 0.0 : n * dx / 20);
    FilmSpec zs = s;
    zs.supply = {z};
    f.push_back(loads(zs, k).force_on_inner);
  }
  Sweep out;
  out.force = f[0].norm();
  for (int n = 1; n <= steps; ++n) {
    const double d = (f[n] - f[n - 1]).norm();
    out.mean += d / steps;
    out.worst = std::max(out.worst, d);
  }
  return out;
}

TEST(FilmReynoldsInvariance, ForceIsContinuousAsAZoneEdgeSlides) {
  const FilmSpec s = reynolds_film(0.5, 48, 12, CavitationKind::kReynolds);
  const FilmKinematics k = displaced(s, 0.5, -kPi / 2, 1000.0);
  for (bool phi_edge : {true, false}) {
    const Sweep edge = sweep_edge(s, k, phi_edge, false);
    const Sweep corner = sweep_edge(s, k, phi_edge, true);
    std::cout << (phi_edge ? "phi" : "x") << " edge: worst step " << edge.worst << " N, mean "
              << edge.mean << " N; with corners worst " << corner.worst << " N, mean "
              << corner.mean << " N, |F| " << corner.force << " N\n";
    EXPECT_LT(edge.worst, 3.0 * edge.mean) << (phi_edge ? "phi" : "x");
    EXPECT_LT(corner.worst, 2e-3 * corner.force) << (phi_edge ? "phi" : "x");
  }
}

// Squeeze toward the bore: the film resists (the squeeze part of the force opposes the
// velocity), for a pure squeeze film and on top of rotation, for every cavitation law.
TEST(FilmReynoldsInvariance, SqueezeTowardTheBoreIsResisted) {
  for (auto cav : {CavitationKind::kGumbel, CavitationKind::kReynolds, CavitationKind::kSmooth}) {
    const FilmSpec s = reynolds_film(0.5, 48, 12, cav);
    for (double omega : {0.0, 1000.0}) {
      for (double dir : {0.0, 1.0, 2.5}) {
        FilmKinematics k = displaced(s, 0.3, dir, omega);
        const Eigen::Vector2d f_still = loads(s, k).force_on_inner;
        k.eccentricity_rate = 0.1 * s.clearance * 1000.0 * k.eccentricity.normalized();
        const Eigen::Vector2d f = loads(s, k).force_on_inner - f_still;
        // Without rotation the film is symmetric about the line of centres: the force is
        // along -e_dot; with rotation it gains a cross-coupled part but still opposes.
        const double alignment = omega == 0.0 ? 0.999 : 0.0;
        EXPECT_LT(f.dot(k.eccentricity_rate),
                  -alignment * f.norm() * k.eccentricity_rate.norm())
            << "omega " << omega << " direction " << dir;
        EXPECT_LT(f.dot(k.eccentricity_rate), 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace whirl::test
