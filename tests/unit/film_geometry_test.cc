// FilmGeometry: thickness of circular and lobed films, its derivatives (against central
// differences), the thinnest point (against dense sampling) and the closure check.
#include "film/film_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "support/film_spec.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kC = 50e-6;

FilmSpec circular_spec() { return test::plain_film(0.02, 0.01, kC, 0.01); }

FilmSpec lobed_spec(ProfileSurface surface) {
  FilmSpec s = circular_spec();
  s.profile = ProfileSpec{3, 0.2, 0.4, surface};
  return s;
}

FilmKinematics moving_state() {
  FilmKinematics k;
  k.eccentricity = {12e-6, -21e-6};
  k.eccentricity_rate = {3e-3, 1.5e-3};
  k.omega_inner = 900.0;
  k.omega_outer = 120.0;
  k.angle_inner = 1.1;
  k.angle_outer = -0.7;
  return k;
}

TEST(FilmGeometry, CircularThicknessIsClearanceMinusProjectedEccentricity) {
  const FilmGeometry g(circular_spec());
  const FilmKinematics k = moving_state();
  const double e = k.eccentricity.norm();
  const double psi = std::atan2(k.eccentricity.y(), k.eccentricity.x());
  for (double phi : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) {
    EXPECT_NEAR(g.thickness(phi, k), kC - e * std::cos(phi - psi), 1e-18);
  }
  const ThicknessMinimum m = g.min_thickness_point(k);
  EXPECT_DOUBLE_EQ(m.thickness, kC - e);
  EXPECT_NEAR(m.phi, psi, 1e-15);
  EXPECT_NEAR(g.eccentricity_ratio(k), e / kC, 1e-15);
}

TEST(FilmGeometry, BoreProfileRotatesWithTheBore) {
  const FilmGeometry g(lobed_spec(ProfileSurface::kBore));
  const FilmKinematics k = moving_state();
  // The lobe crest (c = c_nom (1 + a)) sits at phi0 + theta_s, theta_s = angle_outer.
  EXPECT_NEAR(g.clearance(0.4 + k.angle_outer, k), kC * 1.2, 1e-18);
  EXPECT_NEAR(g.clearance(0.4 + k.angle_outer + kPi / 3.0, k), kC * 0.8, 1e-18);
  EXPECT_DOUBLE_EQ(g.profile_speed(k), k.omega_outer);
}

TEST(FilmGeometry, JournalProfileRotatesWithTheJournal) {
  const FilmGeometry g(lobed_spec(ProfileSurface::kJournal));
  const FilmKinematics k = moving_state();
  EXPECT_NEAR(g.clearance(0.4 + k.angle_inner, k), kC * 1.2, 1e-18);
  EXPECT_DOUBLE_EQ(g.profile_speed(k), k.omega_inner);
}

// dh/dphi and dh/dt against central differences of h (in phi, and in t with the angles
// and the eccentricity advanced at their rates). Step 1e-5: truncation ~1e-10 relative.
TEST(FilmGeometry, DerivativesMatchCentralDifferences) {
  for (ProfileSurface surface : {ProfileSurface::kBore, ProfileSurface::kJournal}) {
    const FilmGeometry g(lobed_spec(surface));
    const FilmKinematics k = moving_state();
    const double dt = 1e-9;
    FilmKinematics later = k, earlier = k;
    for (FilmKinematics* s : {&later, &earlier}) {
      const double sign = s == &later ? 1.0 : -1.0;
      s->eccentricity += sign * dt * k.eccentricity_rate;
      s->angle_inner += sign * dt * k.omega_inner;
      s->angle_outer += sign * dt * k.omega_outer;
    }
    for (double phi : {-2.5, -0.3, 0.9, 2.2}) {
      const double dphi = 1e-5;
      const double slope = (g.thickness(phi + dphi, k) - g.thickness(phi - dphi, k)) / (2 * dphi);
      EXPECT_NEAR(g.thickness_slope(phi, k), slope, 1e-9 * kC);
      const double cslope = (g.clearance(phi + dphi, k) - g.clearance(phi - dphi, k)) / (2 * dphi);
      EXPECT_NEAR(g.clearance_slope(phi, k), cslope, 1e-9 * kC);
      const double rate = (g.thickness(phi, later) - g.thickness(phi, earlier)) / (2 * dt);
      // |dh/dt| ~ c a n omega ~ 1e-2 m/s; rounding of h / dt ~ 1e-21 / 1e-9.
      EXPECT_NEAR(g.thickness_rate(phi, k), rate, 1e-7);
    }
  }
}

// 1, 3 and 6 lobes on the bore and on the journal, eccentricities small (the lobes'
// minima) to large (one minimum), in several directions.
TEST(FilmGeometry, LobedMinimumMatchesDenseSampling) {
  for (const int lobes : {1, 3, 6}) {
    for (const ProfileSurface surface : {ProfileSurface::kBore, ProfileSurface::kJournal}) {
      FilmSpec spec = lobed_spec(surface);
      spec.profile->lobes = lobes;
      const FilmGeometry g(spec);
      FilmKinematics k = moving_state();
      for (const double scale : {0.05, 0.2, 0.7, 1.0}) {
        for (const double angle : {-2.0, 0.3, 1.9}) {
          k.eccentricity = scale * 24e-6 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
          double best = 1.0;
          const int n = 200000;
          for (int i = 0; i < n; ++i) best = std::min(best, g.thickness(2 * kPi * i / n, k));
          const ThicknessMinimum m = g.min_thickness_point(k);
          // Dense sampling is within (2 pi / n)^2 |h''| / 8 ~ 1e-9 c of the true minimum.
          const std::string where = std::to_string(lobes) + " lobes, scale " + std::to_string(scale) +
                                    ", angle " + std::to_string(angle);
          EXPECT_LE(m.thickness, best + 1e-15) << where;
          EXPECT_NEAR(m.thickness, best, 1e-9 * kC) << where;
          EXPECT_NEAR(g.thickness(m.phi, k), m.thickness, 1e-18) << where;
        }
      }
    }
  }
}

// Nearly concentric journals with shallow lobes: the lobes' minima differ by less than the
// sampling's error, and the lowest sample sat in another lobe than the minimum (states found
// by a scan, where refining the lowest sample alone missed by 1.4e-5 ... 4.1e-5 c).
TEST(FilmGeometry, NearlyEqualLobesGiveTheLowestMinimum) {
  struct State {
    int lobes;
    double amplitude, angle_inner, eps, direction;
  };
  for (const State& st :
       {State{6, 0.19310711075494977, 2.2410537555393195, 0.033774758899987975, 4.7348966384708957},
        State{6, 0.16738915470062032, 1.6251951281279942, 0.032963799771165488, 6.2152335871443487},
        State{7, 0.17714229375239599, 3.4509126088325166, 0.00035950634656957653,
              2.9049048698936515},
        State{2, 0.11817274185458408, 2.6643646595193524, 0.00060314408269393309,
              3.0526727401280827}}) {
    FilmSpec spec = lobed_spec(ProfileSurface::kJournal);
    spec.profile->lobes = st.lobes;
    spec.profile->amplitude = st.amplitude;
    const FilmGeometry g(spec);
    FilmKinematics k;
    k.angle_inner = st.angle_inner;
    k.eccentricity = st.eps * kC * Eigen::Vector2d(std::cos(st.direction), std::sin(st.direction));
    double best = 1.0;
    const int n = 200000;
    for (int j = 0; j < n; ++j) best = std::min(best, g.thickness(2 * kPi * j / n, k));
    // The dense sampling's own error is up to ~7e-10 c here; the missed lobes were 1e-5 c off.
    const ThicknessMinimum m = g.min_thickness_point(k);
    EXPECT_LE(m.thickness, best + 1e-15) << st.lobes << " lobes";
    EXPECT_NEAR(m.thickness, best, 1e-8 * kC) << st.lobes << " lobes";
    EXPECT_NEAR(g.thickness(m.phi, k), m.thickness, 1e-18) << st.lobes << " lobes";
  }
}

TEST(FilmGeometry, ClosedFilmThrowsWithLocation) {
  const FilmGeometry g(circular_spec());
  FilmKinematics k;
  k.eccentricity = {0.0, -kC};  // eps = 1: touches at phi = -90 deg
  try {
    g.check_open(k);
    FAIL() << "expected FilmClosedError";
  } catch (const FilmClosedError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("film closes"), std::string::npos) << what;
    EXPECT_NE(what.find("-90.00 deg"), std::string::npos) << what;
    EXPECT_DOUBLE_EQ(e.eccentricity_ratio(), 1.0);
  }
  k.eccentricity = {0.0, -0.999 * kC};
  EXPECT_NO_THROW(g.check_open(k));
  // A lobed bore closes earlier, where its clearance is smallest.
  const FilmGeometry lobed(lobed_spec(ProfileSurface::kBore));
  k.eccentricity = 0.85 * kC * Eigen::Vector2d(std::cos(0.4 + kPi / 3), std::sin(0.4 + kPi / 3));
  EXPECT_THROW(lobed.check_open(k), FilmClosedError);
  // A non-finite state is no open film (a NaN thinnest film, refused).
  k.eccentricity.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lobed.check_open(k), FilmClosedError);
  EXPECT_THROW(g.check_open(k), FilmClosedError);
}

TEST(FilmGeometry, RejectsInvalidSpecs) {
  FilmSpec s = circular_spec();
  s.clearance = 0.0;
  EXPECT_THROW(FilmGeometry{s}, std::invalid_argument);
  s = circular_spec();
  s.radius = -1.0;
  EXPECT_THROW(FilmGeometry{s}, std::invalid_argument);
  s = lobed_spec(ProfileSurface::kBore);
  s.profile->amplitude = 1.0;
  EXPECT_THROW(FilmGeometry{s}, std::invalid_argument);
  s = lobed_spec(ProfileSurface::kBore);
  s.profile->lobes = 0;
  EXPECT_THROW(FilmGeometry{s}, std::invalid_argument);
}

}  // namespace
}  // namespace whirl
