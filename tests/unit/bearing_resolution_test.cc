// Unit tests of Bearing::resolution() (bearing/bearing.h), the per-output accuracy the model
// equilibrium accepts a stalled Newton at: zero for exact loads (linear bearing, closed-form
// film), for a Reynolds film at least its solve-tolerance force and far below the load, and
// for a floating ring on the outputs each film acts on.
#include <gtest/gtest.h>

#include "bearing/bearing.h"
#include "film/film_accuracy.h"
#include "film/film_model.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

BearingInput loaded(double clearance, double shaft_speed) {
  BearingInput in;
  in.position.head<2>() << 0.3 * clearance, -0.4 * clearance;
  in.shaft_speed = shaft_speed;
  return in;
}

TEST(BearingResolution, ZeroForExactLoads) {
  BearingSpec linear;
  linear.name = "k";
  linear.kind = BearingKind::kLinear;
  linear.linear.stiffness << 1e6, 0, 0, 1e6;
  BearingSpec journal;
  journal.name = "short";
  journal.kind = BearingKind::kJournal;
  journal.film = test::laval_film();  // closed-form short film
  for (const BearingSpec& spec : {linear, journal}) {
    const auto b = make_bearing(spec);
    auto ws = b->make_workspace();
    const BearingOutput r = b->resolution(loaded(30e-6, 600.0), *ws);
    EXPECT_EQ(r.force.cwiseAbs().maxCoeff(), 0.0) << spec.name;
  }
}

TEST(BearingResolution, ReynoldsFilmResolvesItsForceToItsSolveTolerance) {
  BearingSpec spec;
  spec.name = "reynolds";
  spec.kind = BearingKind::kJournal;
  spec.film = test::laval_film(FilmModelKind::kReynolds);
  const auto b = make_bearing(spec);
  auto ws = b->make_workspace();
  const BearingInput in = loaded(spec.film.clearance, 600.0);
  const BearingOutput loads = b->evaluate(in, *ws);
  const BearingOutput r = b->resolution(in, *ws);
  const double tol_force =
      film_tolerance_force(*make_film_model(spec.film), loads.max_pressure[0]);
  EXPECT_GT(tol_force, 0.0);
  // resolution() takes the tolerance force at its own warm solve's max|p|, which differs
  // from this solve's by a few solve tolerances (SOR stops at a change of 1e-8).
  EXPECT_GE(r.force(0), tol_force * (1.0 - 1e-7));
  EXPECT_GE(r.force(1), tol_force * (1.0 - 1e-7));
  // The film resolves its force to ~1e-8 (solve tolerance 1e-8 of max|p| times the area).
  EXPECT_LT(r.force.head<2>().maxCoeff(), 1e-6 * loads.force.head<2>().norm());
}

TEST(BearingResolution, FloatingRingAddsBothFilmsOnTheRing) {
  BearingSpec spec;
  spec.name = "ring";
  spec.kind = BearingKind::kFloatingRing;
  spec.ring_mass = 0.003;
  spec.inner = test::plain_film(3.75e-3, 5e-3, 12.5e-6, 7e-3, FilmModelKind::kReynolds);
  spec.outer = test::plain_film(6.5e-3, 8e-3, 35e-6, 7e-3, FilmModelKind::kReynolds);
  const auto b = make_bearing(spec);
  auto ws = b->make_workspace();
  BearingInput in = loaded(12.5e-6, 2000.0);
  in.position.segment<2>(2) << 10e-6, -15e-6;
  in.ring_speed = 600.0;
  const BearingOutput r = b->resolution(in, *ws);
  EXPECT_GT(r.force(0), 0.0);
  EXPECT_GT(r.force(2), r.force(0));  // the ring carries the inner film's part and the outer's
  EXPECT_GT(r.ring_torque, 0.0);
}

}  // namespace
}  // namespace whirl
