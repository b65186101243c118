// Film thickness and clearance profile of one film (docs/design.md §4.2).
#include "film/film_geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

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

// h = c_nom (1 + a cos(n phi - psi)) - ey cos phi - ez sin phi, psi = n (theta_s + phi0),
// sampled by rotations of exp(i phi) and exp(i (n phi - psi)); the lowest sample and every
// sampled local minimum that could lie below the best so far (within twice the sampling's
// error) are refined by Newton on dh/dphi = 0 (docs/numerics.md, "Thinnest point of a lobed
// film").
ThicknessMinimum FilmGeometry::min_thickness_point(const FilmKinematics& k) const {
  if (is_circular()) {
    return {c_nom_ - k.eccentricity.norm(), std::atan2(k.eccentricity.y(), k.eccentricity.x())};
  }
  const double ey = k.eccentricity.x(), ez = k.eccentricity.y();
  const double n = lobes_, ca = c_nom_ * amplitude_;
  const double psi = n * (profile_angle(k) + phase_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(ey) || !std::isfinite(ez) || !std::isfinite(psi)) return {nan, nan};  // closed
  const int samples = 64 + 32 * lobes_;
  const double step = 2.0 * std::numbers::pi / samples;
  thread_local std::vector<double> h;  // no allocation per call after the first
  h.resize(samples);
  const std::complex<double> turn = std::polar(1.0, step), turn_n = std::polar(1.0, n * step);
  std::complex<double> z(1.0, 0.0), zn = std::polar(1.0, -psi);
  int lowest = 0;
  double lowest_h = std::numeric_limits<double>::infinity();
  for (int i = 0; i < samples; ++i, z *= turn, zn *= turn_n) {
    const double hi = c_nom_ + ca * zn.real() - ey * z.real() - ez * z.imag();
    h[i] = hi;
    if (hi < lowest_h) {
      lowest_h = hi;
      lowest = i;
    }
  }
  // A minimum between samples lies at most step^2 max|h''| / 8 below them.
  const double error = 0.125 * step * step * (ca * n * n + k.eccentricity.norm());
  ThicknessMinimum best = refine_minimum(lowest * step, step, psi, k);
  for (int i = 0; i < samples; ++i) {
    const double before = h[i == 0 ? samples - 1 : i - 1], after = h[i == samples - 1 ? 0 : i + 1];
    const bool candidate = h[i] <= before && h[i] <= after && h[i] - 2.0 * error < best.thickness;
    if (i == lowest || !candidate) continue;
    const ThicknessMinimum m = refine_minimum(i * step, step, psi, k);
    if (m.thickness < best.thickness) best = m;
  }
  return {best.thickness, wrap_angle(best.phi)};
}

// Newton on dh/dphi = 0 from the sample at phi in [phi - step, phi + step], bisecting on the
// slope's sign where a step would leave the bracket or h'' <= 0; the sample if that is lower.
ThicknessMinimum FilmGeometry::refine_minimum(double phi, double step, double psi,
                                              const FilmKinematics& k) const {
  const double ey = k.eccentricity.x(), ez = k.eccentricity.y();
  const double n = lobes_, ca = c_nom_ * amplitude_;
  const double sample = phi, sample_h = thickness(phi, k);
  double lo = phi - step, hi = phi + step;
  for (int it = 0; it < 60; ++it) {
    const double c = std::cos(phi), s = std::sin(phi);
    const double cn = std::cos(n * phi - psi), sn = std::sin(n * phi - psi);
    const double slope = -ca * n * sn + ey * s - ez * c;
    const double curvature = -ca * n * n * cn + ey * c + ez * s;
    if (slope == 0.0) break;
    (slope > 0.0 ? hi : lo) = phi;
    double next = curvature > 0.0 ? phi - slope / curvature : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - phi) <= 1e-15 * (1.0 + std::abs(phi));
    phi = next;
    if (done) break;
  }
  const double h = thickness(phi, k);
  return h < sample_h ? ThicknessMinimum{h, phi} : ThicknessMinimum{sample_h, sample};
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
