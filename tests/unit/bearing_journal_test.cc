// Unit tests of JournalBearing: it hands the journal state to its film (eccentricity =
// journal position, inner surface = shaft, fixed bore) and returns the film's loads; a
// film that closes is reported with the bearing's name.
#include <gtest/gtest.h>

#include <numbers>

#include "bearing/bearing.h"
#include "bearing/journal_bearing.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

FilmSpec short_film() { return test::laval_film(); }  // paper App. A.1 Laval rotor bearing

TEST(JournalBearing, ReturnsTheFilmLoadsOfTheJournalState) {
  BearingSpec spec;
  spec.name = "left";
  spec.kind = BearingKind::kJournal;
  spec.film = short_film();
  const auto bearing = make_bearing(spec);
  ASSERT_EQ(bearing->num_positions(), 2);
  ASSERT_FALSE(bearing->has_ring());
  EXPECT_EQ(bearing->clearances(), std::vector<double>{spec.film.clearance});

  BearingInput in;
  in.position.head<2>() << 0.3 * spec.film.clearance, -0.4 * spec.film.clearance;
  in.velocity.head<2>() << 1e-4, 2e-4;
  in.shaft_speed = 2000.0;
  in.shaft_angle = 0.7;
  auto ws = bearing->make_workspace();
  const BearingOutput out = bearing->evaluate(in, *ws);

  const auto film = make_film_model(spec.film);
  auto fws = film->make_workspace();
  FilmKinematics k;
  k.eccentricity = in.position.head<2>();
  k.eccentricity_rate = in.velocity.head<2>();
  k.omega_inner = in.shaft_speed;
  k.angle_inner = in.shaft_angle;
  const FilmLoads loads = film->compute(k, *fws);
  EXPECT_EQ(out.force.head<2>(), loads.force_on_inner);
  EXPECT_GT(out.force.head<2>().norm(), 0.0);
  EXPECT_EQ(out.force.tail<2>(), Eigen::Vector2d::Zero());
  EXPECT_EQ(out.ring_torque, 0.0);
  EXPECT_EQ(out.friction_torque[0], loads.torque_on_inner);
  EXPECT_EQ(out.eccentricity_ratio[0], loads.eccentricity_ratio);
  EXPECT_NEAR(out.eccentricity_ratio[0], 0.5, 1e-12);
  EXPECT_EQ(out.max_pressure[0], loads.max_pressure);
}

TEST(JournalBearing, ClosedFilmNamesTheBearing) {
  BearingSpec spec;
  spec.name = "left";
  spec.kind = BearingKind::kJournal;
  spec.film = short_film();
  const auto bearing = make_bearing(spec);
  BearingInput in;
  in.position(0) = 1.01 * spec.film.clearance;
  in.shaft_speed = 1000.0;
  auto ws = bearing->make_workspace();
  try {
    bearing->evaluate(in, *ws);
    FAIL() << "a closed film must throw";
  } catch (const FilmClosedError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bearing 'left': ", 0), 0u) << e.what();
    EXPECT_NEAR(e.eccentricity_ratio(), 1.01, 1e-9);
  }
}

// films_open() (the recorder's check before it uses a known force) agrees with the film's
// own closure test: a three-lobe bore (a = 0.1) closes from eps 0.9 towards a lobe's
// thinnest clearance and stays open to eps 1.1 towards its widest.
TEST(JournalBearing, FilmsOpenAgreesWithTheFilmsClosureTest) {
  BearingSpec spec;
  spec.name = "left";
  spec.kind = BearingKind::kJournal;
  spec.film = short_film();
  spec.film.profile = ProfileSpec{3, 0.1, 0.0, ProfileSurface::kBore};
  const auto bearing = make_bearing(spec);
  auto ws = bearing->make_workspace();
  int open = 0, closed = 0;
  for (double eps : {0.5, 0.89, 0.91, 0.95, 1.05, 1.12}) {
    for (int j = 0; j < 48; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / 48;
      BearingInput in;
      in.position.head<2>() << eps * spec.film.clearance * std::cos(phi), eps * spec.film.clearance * std::sin(phi);
      in.shaft_speed = 1000.0;
      bool evaluates = true;
      try {
        bearing->evaluate(in, *ws);
      } catch (const FilmClosedError&) {
        evaluates = false;
      }
      EXPECT_EQ(bearing->films_open(in), evaluates) << "eps " << eps << ", phi " << phi;
      (evaluates ? open : closed) += 1;
    }
  }
  EXPECT_GT(open, 150);   // both outcomes occur: eps 0.91-1.05 close near some lobes only
  EXPECT_GT(closed, 50);
}

TEST(JournalBearing, InvalidFilmNamesTheBearing) {
  BearingSpec spec;
  spec.name = "left";
  spec.kind = BearingKind::kJournal;
  spec.film = short_film();
  spec.film.clearance = -1.0;
  try {
    make_bearing(spec);
    FAIL() << "an invalid film must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bearing 'left', film: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace whirl
