// Unit tests of FloatingRingBearing: the kinematics each film receives (inner: shaft in
// the ring bore; outer: ring in the housing), the loads on shaft and ring, the force
// balance shaft + ring + housing = 0, the ring torque and its sign (the shaft drags a
// ring at rest forward, the housing brakes a spinning ring), the ring-angle column of a
// lobed ring, and named film errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bearing/bearing.h"
#include "bearing/floating_ring_bearing.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

class NoWorkspace final : public FilmWorkspace {};

// A film with made-up loads that records the kinematics it was given and closes at
// |e| >= c:  F = -k e - d e',  T_inner = -beta (w_i - w_o) = -T_outer.
class RecordingFilm final : public FilmModel {
 public:
  RecordingFilm(FilmSpec spec, double k, std::shared_ptr<FilmKinematics> record)
      : spec_(spec), k_(k), record_(std::move(record)) {}
  FilmLoads compute(const FilmKinematics& kin, FilmWorkspace&) const override {
    *record_ = kin;
    const double ratio = kin.eccentricity.norm() / spec_.clearance;
    if (ratio >= 1.0) throw FilmClosedError("film closes", ratio);
    FilmLoads l;
    l.force_on_inner = -k_ * kin.eccentricity - 1e-3 * k_ * kin.eccentricity_rate;
    l.torque_on_inner = -1e-5 * k_ * (kin.omega_inner - kin.omega_outer);
    l.torque_on_outer = -l.torque_on_inner;
    l.eccentricity_ratio = ratio;
    l.max_pressure = k_;
    return l;
  }
  std::unique_ptr<FilmWorkspace> make_workspace() const override {
    return std::make_unique<NoWorkspace>();
  }
  const FilmSpec& spec() const override { return spec_; }

 private:
  FilmSpec spec_;
  double k_;
  std::shared_ptr<FilmKinematics> record_;
};

// Paper App. A.2 turbocharger ring: shaft radius 3.75 mm, inner clearance 12.5 um, ring
// outer radius 6.5 mm, outer clearance 35 um, film lengths 5 and 8 mm.
FilmSpec inner_film() { return test::plain_film(3.75e-3, 5e-3, 12.5e-6, 6.4e-3); }
FilmSpec outer_film() { return test::plain_film(6.5e-3, 8e-3, 35e-6, 6.4e-3); }

// The turbine ring bearing with those films and a 3 g ring.
BearingSpec turbine_ring() {
  BearingSpec spec;
  spec.name = "turbine";
  spec.kind = BearingKind::kFloatingRing;
  spec.inner = inner_film();
  spec.outer = outer_film();
  spec.ring_mass = 3e-3;
  return spec;
}

struct Recorded {
  std::shared_ptr<FilmKinematics> inner = std::make_shared<FilmKinematics>();
  std::shared_ptr<FilmKinematics> outer = std::make_shared<FilmKinematics>();
};

FloatingRingBearing recording_bearing(const Recorded& r) {
  return FloatingRingBearing("turbine", std::make_unique<RecordingFilm>(inner_film(), 1e6, r.inner),
                             std::make_unique<RecordingFilm>(outer_film(), 3e5, r.outer), 3e-3,
                             1e-12);
}

BearingInput some_state() {
  BearingInput in;
  in.position << 6e-6, -2e-6, 10e-6, 4e-6;
  in.velocity << 1e-3, 2e-3, -3e-4, 5e-4;
  in.ring_speed = 1500.0;
  in.ring_angle = 0.4;
  in.shaft_speed = 6000.0;
  in.shaft_angle = 1.1;
  return in;
}

TEST(FloatingRingBearing, EachFilmSeesItsOwnKinematics) {
  const Recorded r;
  const FloatingRingBearing b = recording_bearing(r);
  EXPECT_EQ(b.num_positions(), 4);
  EXPECT_TRUE(b.has_ring());
  EXPECT_EQ(b.ring_mass(), 3e-3);
  EXPECT_EQ(b.clearances(), (std::vector<double>{12.5e-6, 35e-6}));
  const BearingInput in = some_state();
  auto ws = b.make_workspace();
  b.evaluate(in, *ws);
  EXPECT_EQ(r.inner->eccentricity, in.position.head<2>() - in.position.tail<2>());
  EXPECT_EQ(r.inner->eccentricity_rate, in.velocity.head<2>() - in.velocity.tail<2>());
  EXPECT_EQ(r.inner->omega_inner, 6000.0);
  EXPECT_EQ(r.inner->omega_outer, 1500.0);
  EXPECT_EQ(r.inner->angle_inner, 1.1);
  EXPECT_EQ(r.inner->angle_outer, 0.4);
  EXPECT_EQ(r.outer->eccentricity, in.position.tail<2>());
  EXPECT_EQ(r.outer->eccentricity_rate, in.velocity.tail<2>());
  EXPECT_EQ(r.outer->omega_inner, 1500.0);
  EXPECT_EQ(r.outer->omega_outer, 0.0);
  EXPECT_EQ(r.outer->angle_inner, 0.4);
  EXPECT_EQ(r.outer->angle_outer, 0.0);
}

// A film that counts its solves, with the loads of RecordingFilm.
class CountingFilm final : public FilmModel {
 public:
  CountingFilm(FilmSpec spec, double k, std::shared_ptr<int> calls)
      : film_(spec, k, std::make_shared<FilmKinematics>()), calls_(std::move(calls)) {}
  FilmLoads compute(const FilmKinematics& kin, FilmWorkspace& ws) const override {
    ++*calls_;
    return film_.compute(kin, ws);
  }
  std::unique_ptr<FilmWorkspace> make_workspace() const override { return film_.make_workspace(); }
  const FilmSpec& spec() const override { return film_.spec(); }

 private:
  RecordingFilm film_;
  std::shared_ptr<int> calls_;
};

// The difference columns of the journal's position and velocity leave the outer film's
// state unchanged: of coefficients()' 18 evaluations the outer film is solved for the first
// and for the 10 that move the ring (its position, velocity and speed), and the columns are
// still those of the linear made-up films (F_inner = -k_i (q_j - q_r) - 1e-3 k_i (v_j - v_r)).
TEST(FloatingRingBearing, OuterFilmSolvedAgainOnlyWhenTheRingMoves) {
  const auto inner_calls = std::make_shared<int>(0), outer_calls = std::make_shared<int>(0);
  const FloatingRingBearing b("turbine", std::make_unique<CountingFilm>(inner_film(), 1e6, inner_calls),
                              std::make_unique<CountingFilm>(outer_film(), 3e5, outer_calls), 3e-3, 1e-12);
  auto ws = b.make_workspace();
  const BearingCoefficients c = b.coefficients(some_state(), *ws);
  EXPECT_EQ(*inner_calls, 18);
  EXPECT_EQ(*outer_calls, 11);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(c.stiffness(j, j), 1e6, 1e-6 * 1e6);
    EXPECT_NEAR(c.stiffness(2 + j, j), -1e6, 1e-6 * 1e6);  // the ring carries -F_inner
    EXPECT_NEAR(c.stiffness(2 + j, 2 + j), 1e6 + 3e5, 1e-6 * 1e6);
    EXPECT_NEAR(c.damping(2 + j, j), -1e3, 1e-6 * 1e3);
  }
  // A moved ring solves the outer film again; the same state again does not.
  BearingInput moved = some_state();
  moved.position(2) += 1e-7;
  const int before = *outer_calls;
  const BearingOutput out = b.evaluate(moved, *ws);
  EXPECT_EQ(*outer_calls, before + 1);
  EXPECT_EQ(b.evaluate(moved, *ws).force, out.force);
  EXPECT_EQ(*outer_calls, before + 1);
}

// Forward differences (the run-up's Newton matrix): the state and one point per column,
// 10 inner and 6 outer solves (the state, the ring's 4 positions and velocities and its
// speed), and for the linear made-up films the same columns as central differences.
TEST(FloatingRingBearing, ForwardDifferencesHalveTheSolves) {
  const auto inner_calls = std::make_shared<int>(0), outer_calls = std::make_shared<int>(0);
  const FloatingRingBearing b("turbine", std::make_unique<CountingFilm>(inner_film(), 1e6, inner_calls),
                              std::make_unique<CountingFilm>(outer_film(), 3e5, outer_calls), 3e-3, 1e-12);
  auto ws = b.make_workspace();
  const BearingCoefficients f = b.coefficients(some_state(), *ws, Differences::kForward);
  EXPECT_EQ(*inner_calls, 10);
  EXPECT_EQ(*outer_calls, 6);
  const BearingCoefficients c = b.coefficients(some_state(), *ws);
  EXPECT_LT((f.stiffness - c.stiffness).norm(), 1e-6 * c.stiffness.norm());
  EXPECT_LT((f.damping - c.damping).norm(), 1e-6 * c.damping.norm());
  EXPECT_LT((f.ring_speed - c.ring_speed).norm(), 1e-6 * c.ring_speed.norm());
  EXPECT_GT(c.ring_speed.norm(), 0.0);
}

TEST(FloatingRingBearing, LoadsOnShaftAndRingBalanceTheHousing) {
  const Recorded r;
  const FloatingRingBearing b = recording_bearing(r);
  const BearingInput in = some_state();
  auto ws = b.make_workspace();
  const BearingOutput out = b.evaluate(in, *ws);
  // The same loads from the films directly.
  auto nws = std::make_unique<NoWorkspace>();
  const FilmLoads li = RecordingFilm(inner_film(), 1e6, r.inner).compute(*r.inner, *nws);
  const FilmLoads lo = RecordingFilm(outer_film(), 3e5, r.outer).compute(*r.outer, *nws);
  EXPECT_EQ(out.force.head<2>(), li.force_on_inner);
  EXPECT_EQ(out.force.tail<2>(), lo.force_on_inner - li.force_on_inner);
  const Eigen::Vector2d housing = -lo.force_on_inner;
  EXPECT_LT((out.force.head<2>() + out.force.tail<2>() + housing).norm(),
            1e-15 * li.force_on_inner.norm());
  EXPECT_GT(lo.force_on_inner.norm(), 0.0);
  EXPECT_EQ(out.ring_torque, li.torque_on_outer + lo.torque_on_inner);
  EXPECT_EQ(out.friction_torque[0], li.torque_on_inner);
  EXPECT_EQ(out.friction_torque[1], lo.torque_on_inner);
  EXPECT_EQ(out.max_pressure[0], 1e6);
  EXPECT_EQ(out.max_pressure[1], 3e5);
}

TEST(FloatingRingBearing, RingTorqueSignWithShortFilms) {
  // Petroff drag of real (short) films on a centred ring: a ring at rest is driven by the
  // shaft (torque > 0 about +x for Omega > 0); a ring turning with the shaft feels only
  // the housing's drag (< 0); in between the torque vanishes (the ring's running speed).
  BearingSpec spec = turbine_ring();
  const auto b = make_bearing(spec);
  auto ws = b->make_workspace();
  BearingInput in;
  in.shaft_speed = 6000.0;
  in.ring_speed = 0.0;
  const double driven = b->evaluate(in, *ws).ring_torque;
  in.ring_speed = in.shaft_speed;
  const double braked = b->evaluate(in, *ws).ring_torque;
  EXPECT_GT(driven, 0.0);
  EXPECT_LT(braked, 0.0);
  // Force balance with real films off centre: the outer film's load on its inner surface
  // (the ring) is what the housing gives back.
  in.position << 5e-6, -3e-6, 12e-6, -8e-6;
  in.ring_speed = 2000.0;
  const BearingOutput out = b->evaluate(in, *ws);
  const auto outer = make_film_model(spec.outer);
  auto ows = outer->make_workspace();
  FilmKinematics ko;
  ko.eccentricity = in.position.tail<2>();
  ko.omega_inner = in.ring_speed;
  const Eigen::Vector2d housing = -outer->compute(ko, *ows).force_on_inner;
  EXPECT_LT((out.force.head<2>() + out.force.tail<2>() + housing).norm(),
            1e-12 * out.force.head<2>().norm());
  EXPECT_GT(out.force.head<2>().norm(), 0.0);
}

// Circular films do not depend on the ring angle: that Jacobian column is exactly zero (not
// finite-difference noise, which showed up as a spurious real eigenvalue of ~+3e-3 1/s in the
// turbocharger). A lobed ring bore makes the loads depend on the angle.
TEST(FloatingRingBearing, RingAngleColumnOnlyWithAProfileOnTheRing) {
  BearingSpec spec = turbine_ring();
  BearingInput in;
  in.position << 5e-6, -3e-6, 12e-6, -8e-6;
  in.shaft_speed = 6000.0;
  in.ring_speed = 2000.0;
  {
    const auto b = make_bearing(spec);
    auto ws = b->make_workspace();
    EXPECT_FALSE(b->loads_depend_on_ring_angle());
    EXPECT_EQ(b->coefficients(in, *ws).ring_angle.norm(), 0.0);
  }
  spec.inner.profile = ProfileSpec{3, 0.1, 0.0, ProfileSurface::kBore};
  const auto lobed = make_bearing(spec);
  auto ws = lobed->make_workspace();
  EXPECT_TRUE(lobed->loads_depend_on_ring_angle());
  EXPECT_GT(lobed->coefficients(in, *ws).ring_angle.norm(), 0.0);
}

// The ring-angle column of a lobed ring (run-up Jacobian, issue #4), checked two ways:
// (1) against the definition, a central difference of evaluate() over the ring angle with
// a step 10 times that of coefficients() (truncation (n h)^2 / 6 = 1.5e-6 relative for
// n = 3 lobes, h = 1e-3); (2) against the films' rotational invariance, which owes nothing
// to the angle column: turning housing-free kinematics (positions, velocities) and the ring
// (which carries both profiles) by the same angle d turns the forces by d and leaves the
// torque, so F(theta + d, R p, R v) = R F(theta, p, v) and, at d = 0 with J = dR/dd,
//   dF/dtheta = J F - dF/dp (J p) - dF/dv (J v),   dT/dtheta = -dT/dp (J p) - dT/dv (J v),
// i.e. ring_angle = -dF/dtheta from the stiffness and damping columns (docs/design.md §2 signs).
// A circular ring (no profile) has exactly zero there (RingAngleColumnOnlyWithAProfileOnTheRing).
TEST(FloatingRingBearing, LobedRingAngleColumnIsTheDerivativeOfTheLoads) {
  BearingSpec spec = turbine_ring();
  spec.inner.profile = ProfileSpec{3, 0.2, 0.3, ProfileSurface::kBore};     // ring bore
  spec.outer.profile = ProfileSpec{3, 0.15, -0.2, ProfileSurface::kJournal};  // ring outside
  const auto b = make_bearing(spec);
  ASSERT_TRUE(b->loads_depend_on_ring_angle());
  auto ws = b->make_workspace();
  BearingInput in;
  in.position << 4e-6, -3e-6, 10e-6, -6e-6;
  in.velocity << 2e-3, -1e-3, 5e-4, 8e-4;
  in.shaft_speed = 6000.0;
  in.ring_speed = 2000.0;
  in.ring_angle = 0.4;
  in.shaft_angle = 1.1;
  const BearingCoefficients c = b->coefficients(in, *ws);
  ASSERT_EQ(c.ring_angle.size(), 5);
  const auto outputs = [&](double angle) {
    BearingInput x = in;
    x.ring_angle = angle;
    const BearingOutput o = b->evaluate(x, *ws);
    Eigen::Matrix<double, 5, 1> y;
    y << o.force, o.ring_torque;
    return y;
  };
  const double h = 1e-3;
  const Eigen::Matrix<double, 5, 1> by_difference = -(outputs(in.ring_angle + h) - outputs(in.ring_angle - h)) / (2.0 * h);
  // Forces (N) and torque (N m) apart: their scales differ by ~1e3.
  const auto forces = [](const Eigen::VectorXd& y) { return Eigen::Vector4d(y.head<4>()); };
  EXPECT_GT(forces(c.ring_angle).norm(), 1e-2 * outputs(in.ring_angle).head<4>().norm());
  EXPECT_LT((forces(c.ring_angle) - forces(by_difference)).norm(), 1e-5 * forces(by_difference).norm())
      << c.ring_angle.transpose() << "\n" << by_difference.transpose();
  EXPECT_NEAR(c.ring_angle(4), by_difference(4), 1e-5 * std::abs(by_difference(4)));

  Eigen::Matrix4d rotate = Eigen::Matrix4d::Zero();  // J on each lateral pair
  rotate(1, 0) = rotate(3, 2) = 1.0;
  rotate(0, 1) = rotate(2, 3) = -1.0;
  const Eigen::Matrix<double, 5, 1> f = outputs(in.ring_angle);
  Eigen::Matrix<double, 5, 1> invariance = c.stiffness * (rotate * in.position) + c.damping * (rotate * in.velocity);
  invariance.head<4>() += rotate * f.head<4>();
  EXPECT_LT((forces(c.ring_angle) - forces(-invariance)).norm(), 1e-5 * forces(invariance).norm())
      << c.ring_angle.transpose() << "\n" << -invariance.transpose();
  EXPECT_NEAR(c.ring_angle(4), -invariance(4), 1e-5 * std::abs(invariance(4)));
}

TEST(FloatingRingBearing, ClosedFilmNamesBearingAndFilm) {
  const Recorded r;
  const FloatingRingBearing b = recording_bearing(r);
  auto ws = b.make_workspace();
  BearingInput in = some_state();
  in.position.tail<2>() << 36e-6, 0.0;  // ring beyond the outer clearance
  in.position.head<2>() = in.position.tail<2>();
  try {
    b.evaluate(in, *ws);
    FAIL() << "a closed film must throw";
  } catch (const FilmClosedError& e) {
    EXPECT_EQ(std::string(e.what()), "bearing 'turbine', outer film: film closes");
    EXPECT_NEAR(e.eccentricity_ratio(), 36.0 / 35.0, 1e-12);
  }
  in.position.head<2>() << 36e-6 + 13e-6, 0.0;
  in.position.tail<2>() << 0.0, 0.0;
  in.position(2) = 1e-6;
  try {
    b.evaluate(in, *ws);
    FAIL() << "a closed film must throw";
  } catch (const FilmClosedError& e) {
    EXPECT_EQ(std::string(e.what()), "bearing 'turbine', inner film: film closes");
  }
}

TEST(FloatingRingBearing, RejectsARingWithoutWall) {
  FilmSpec outer = outer_film();
  outer.radius = inner_film().radius + 10e-6;  // below the bore radius R_i + c_i
  const auto r = std::make_shared<FilmKinematics>();
  EXPECT_THROW(FloatingRingBearing("turbine", std::make_unique<RecordingFilm>(inner_film(), 1, r),
                                   std::make_unique<RecordingFilm>(outer, 1, r), 3e-3, 0.0),
               std::invalid_argument);
  EXPECT_THROW(FloatingRingBearing("turbine", std::make_unique<RecordingFilm>(inner_film(), 1, r),
                                   std::make_unique<RecordingFilm>(outer_film(), 1, r), -1.0, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace whirl
