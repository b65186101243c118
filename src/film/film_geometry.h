// FilmGeometry: clearance profile and film thickness of one journal-bearing film and its
// time and angle derivatives (docs/design.md §4.2, paper Sec. 2.4), shared by every film model.
//
// Conventions: phi is the fixed-frame film angle from +y toward +z. The eccentricity is the
// inner centre minus the outer centre, so the film is thinnest where n(phi) points along e:
//   h(phi, t) = c(phi - theta_s) - e_y cos(phi) - e_z sin(phi),
//   c(psi)    = c_nom (1 + a cos(n (psi - phi0)))            (circular: a = 0),
// with theta_s the rotation angle of the surface that carries the profile (angle_outer for
// surface = bore, angle_inner for surface = journal). A journal profile is treated as the
// same clearance variation carried by the journal (docs/design.md §4.2): the film sees only h.
// The film is thin: one radius R = FilmSpec::radius serves as R_i = R_a in eqs. (3)-(10),
// an O(c/R) approximation of the same order as those the Reynolds equation makes.
#pragma once

#include "film/film_model.h"
#include "io/case_spec.h"

namespace whirl {

// h, dh/dphi and dh/dt at one angle (one sin/cos evaluation for all three).
struct LocalThickness {
  double thickness = 0.0;  // m
  double slope = 0.0;      // dh/dphi, m
  double rate = 0.0;       // dh/dt, m/s
};

// Where the film is thinnest.
struct ThicknessMinimum {
  double thickness = 0.0;  // m
  double phi = 0.0;        // rad, fixed frame, in (-pi, pi]
};

class FilmGeometry {
 public:
  // Throws std::invalid_argument naming the field when the spec is not a valid film
  // (radius, length, clearance, viscosity > 0; profile lobes >= 1, amplitude in [0, 1)).
  explicit FilmGeometry(const FilmSpec& spec);

  double nominal_clearance() const { return c_nom_; }  // m
  double radius() const { return radius_; }             // m, R in eqs. (3)-(10)
  double length() const { return length_; }             // m
  bool is_circular() const { return amplitude_ == 0.0; }
  ProfileSurface profile_surface() const { return surface_; }
  int lobes() const { return lobes_; }  // 0 without a profile

  // theta_s and omega_s: angle and angular speed of the surface carrying the profile
  // (0 for a circular film).
  double profile_angle(const FilmKinematics& k) const;
  double profile_speed(const FilmKinematics& k) const;

  // Eq. (3)'s (omega_i R_i + omega_a R_a) / R_a with R_i = R_a: omega_i + omega_a, rad/s.
  static double wedge_speed(const FilmKinematics& k) { return k.omega_inner + k.omega_outer; }

  // c(phi - theta_s) and its phi-derivative, at the fixed-frame angle phi.
  double clearance(double phi, const FilmKinematics& k) const;
  double clearance_slope(double phi, const FilmKinematics& k) const;

  // h(phi), dh/dphi and the fixed-frame local rate dh/dt at constant phi:
  //   dh/dt = -c'(phi - theta_s) omega_s - e_y' cos(phi) - e_z' sin(phi).
  // With this dh/dt, eq. (3) carries the profile's rotation, i.e. eq. (4) to O(c/R).
  double thickness(double phi, const FilmKinematics& k) const;
  double thickness_slope(double phi, const FilmKinematics& k) const;
  double thickness_rate(double phi, const FilmKinematics& k) const;
  LocalThickness local_thickness(double phi, const FilmKinematics& k) const;

  double eccentricity_ratio(const FilmKinematics& k) const;  // |e| / c_nom

  // Exact for a circular film (c_nom - |e| along e); for a profile, the minimum of h over
  // a fine sampling refined by Newton's method on dh/dphi (to roundoff).
  ThicknessMinimum min_thickness_point(const FilmKinematics& k) const;
  double min_thickness(const FilmKinematics& k) const { return min_thickness_point(k).thickness; }

  // Throws FilmClosedError("film closes: h_min = ... m at phi = ... deg (eccentricity
  // ratio ...)") when h <= 0 anywhere; returns the minimum otherwise.
  ThicknessMinimum check_open(const FilmKinematics& k) const;

 private:
  // min_thickness_point()'s refinement of the sample at phi (spacing step; psi: the lobes'
  // phase n (theta_s + phi0)).
  ThicknessMinimum refine_minimum(double phi, double step, double psi, const FilmKinematics& k) const;

  double radius_, length_, c_nom_;
  int lobes_ = 0;
  double amplitude_ = 0.0;
  double phase_ = 0.0;
  ProfileSurface surface_ = ProfileSurface::kBore;
};

}  // namespace whirl
