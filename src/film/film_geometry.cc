// Film thickness and clearance profile of one film (docs/design.md §4.2).
#include "film/film_geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace whirl {

namespace {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(
        fmt::format("film: {} = {:g}; expected a finite value > 0", name, value));
  }
}

double wrap_angle(double phi) {
  return std::remainder(phi, 2.0 * std::numbers::pi);
}

}  // namespace

FilmGeometry::FilmGeometry(const FilmSpec& spec)
    : radius_(spec.radius), length_(spec.length), c_nom_(spec.clearance) {
  require_positive(spec.radius, "radius");
  require_positive(spec.length, "length");
  require_positive(spec.clearance, "clearance");
  require_positive(spec.viscosity, "viscosity");
  if (spec.profile) {
    const ProfileSpec& p = *spec.profile;
    if (p.lobes < 1) {
      throw std::invalid_argument(
          fmt::format("film: profile.lobes = {}; expected an integer >= 1", p.lobes));
    }
    if (!(p.amplitude >= 0.0 && p.amplitude < 1.0)) {
      throw std::invalid_argument(fmt::format(
          "film: profile.amplitude = {:g}; expected a value in [0, 1)", p.amplitude));
    }
    if (!std::isfinite(p.phase)) {
      throw std::invalid_argument("film: profile.phase is not finite");
    }
    lobes_ = p.lobes;
    amplitude_ = p.amplitude;
    phase_ = p.phase;
    surface_ = p.surface;
  }
}

double FilmGeometry::profile_angle(const FilmKinematics& k) const {
  if (is_circular()) return 0.0;
  return surface_ == ProfileSurface::kBore ? k.angle_outer : k.angle_inner;
}

double FilmGeometry::profile_speed(const FilmKinematics& k) const {
  if (is_circular()) return 0.0;
  return surface_ == ProfileSurface::kBore ? k.omega_outer : k.omega_inner;
}

double FilmGeometry::clearance(double phi, const FilmKinematics& k) const {
  if (is_circular()) return c_nom_;
  return c_nom_ * (1.0 + amplitude_ * std::cos(lobes_ * (phi - profile_angle(k) - phase_)));
}

double FilmGeometry::clearance_slope(double phi, const FilmKinematics& k) const {
  if (is_circular()) return 0.0;
  return -c_nom_ * amplitude_ * lobes_ *
         std::sin(lobes_ * (phi - profile_angle(k) - phase_));
}

double FilmGeometry::thickness(double phi, const FilmKinematics& k) const {
  return clearance(phi, k) - k.eccentricity.x() * std::cos(phi) -
         k.eccentricity.y() * std::sin(phi);
}

double FilmGeometry::thickness_slope(double phi, const FilmKinematics& k) const {
  return clearance_slope(phi, k) + k.eccentricity.x() * std::sin(phi) -
         k.eccentricity.y() * std::cos(phi);
}

double FilmGeometry::thickness_rate(double phi, const FilmKinematics& k) const {
  return -clearance_slope(phi, k) * profile_speed(k) -
         k.eccentricity_rate.x() * std::cos(phi) - k.eccentricity_rate.y() * std::sin(phi);
}

LocalThickness FilmGeometry::local_thickness(double phi, const FilmKinematics& k) const {
  const double c = std::cos(phi), s = std::sin(phi);
  const double ey = k.eccentricity.x(), ez = k.eccentricity.y();
  LocalThickness out;
  out.thickness = clearance(phi, k) - ey * c - ez * s;
  const double c_slope = clearance_slope(phi, k);
  out.slope = c_slope + ey * s - ez * c;
  out.rate = -c_slope * profile_speed(k) - k.eccentricity_rate.x() * c -
             k.eccentricity_rate.y() * s;
  return out;
}

double FilmGeometry::eccentricity_ratio(const FilmKinematics& k) const {
  return k.eccentricity.norm() / c_nom_;
}

ThicknessMinimum FilmGeometry::min_thickness_point(const FilmKinematics& k) const {
  const double e = k.eccentricity.norm();
  const double phi_e = std::atan2(k.eccentricity.y(), k.eccentricity.x());
  if (is_circular()) return {c_nom_ - e, phi_e};

  // Sample finely enough to resolve every lobe, then refine the best bracket.
  const int samples = 64 + 32 * lobes_;
  const double step = 2.0 * std::numbers::pi / samples;
  int best = 0;
  double best_h = thickness(0.0, k);
  for (int i = 1; i < samples; ++i) {
    const double h = thickness(i * step, k);
    if (h < best_h) {
      best_h = h;
      best = i;
    }
  }
  // Golden-section search on [phi_best - step, phi_best + step], which holds the minimum
  // because h is smooth and the sampling resolves its curvature (>= 32 points per lobe).
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = (best - 1) * step, b = (best + 1) * step;
  double x1 = b - inv_phi * (b - a), x2 = a + inv_phi * (b - a);
  double h1 = thickness(x1, k), h2 = thickness(x2, k);
  for (int it = 0; it < 80 && b - a > 1e-13; ++it) {
    if (h1 < h2) {
      b = x2;
      x2 = x1;
      h2 = h1;
      x1 = b - inv_phi * (b - a);
      h1 = thickness(x1, k);
    } else {
      a = x1;
      x1 = x2;
      h1 = h2;
      x2 = a + inv_phi * (b - a);
      h2 = thickness(x2, k);
    }
  }
  const double phi = 0.5 * (a + b);
  const double h = thickness(phi, k);
  if (h < best_h) return {h, wrap_angle(phi)};
  return {best_h, wrap_angle(best * step)};
}

ThicknessMinimum FilmGeometry::check_open(const FilmKinematics& k) const {
  const ThicknessMinimum m = min_thickness_point(k);
  if (!(m.thickness > 0.0)) {
    const double ratio = eccentricity_ratio(k);
    throw FilmClosedError(
        fmt::format("film closes: h_min = {:.4g} m at phi = {:.2f} deg (eccentricity "
                    "ratio {:.6g})",
                    m.thickness, m.phi * 180.0 / std::numbers::pi, ratio),
        ratio);
  }
  return m;
}

}  // namespace whirl
