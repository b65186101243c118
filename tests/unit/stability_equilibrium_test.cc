// Unit tests of solve_equilibrium (stability/equilibrium.h), linearize_at_equilibrium and the
// warm-started EquilibriumLinearizer (stability/operating_point.h): a linear bearing (exact
// solution K q = F_g), a short bearing against the closed-form load relation and attitude
// angle, warm start against start from rest (and that warm starts succeed, over the shipped
// Laval case's Campbell sweep too), and the failure message.
#include "stability/equilibrium.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

#include "io/case_reader.h"
#include "stability/campbell.h"
#include "stability/modal_solver.h"
#include "stability/operating_point.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;

CaseSpec one_node(double mass) {
  CaseSpec spec;
  NodeSpec n;
  n.name = "journal";
  n.mass = mass;
  spec.rotor.nodes.push_back(n);
  return spec;
}

TEST(Equilibrium, LinearBearingSolvesKqEqualsGravity) {
  CaseSpec spec = one_node(3.0);
  BearingSpec b;
  b.name = "b";
  b.kind = BearingKind::kLinear;
  b.linear.stiffness << 2e6, 5e5, -4e5, 3e6;
  spec.bearings.push_back(b);
  const Model model = build_model(spec);
  ModelWorkspace ws = model.make_workspace();
  const EquilibriumResult eq = solve_equilibrium(model, 100.0, ws);
  ASSERT_TRUE(eq.converged) << eq.message;
  const Eigen::Vector2d q = b.linear.stiffness.lu().solve(Eigen::Vector2d(0.0, -9.81 * 3.0));
  EXPECT_LT((eq.state.q - q).norm(), 1e-12 * q.norm());
  EXPECT_EQ(eq.state.shaft_speed, 100.0);
}

TEST(Equilibrium, ShortBearingMatchesClosedForm) {
  // Ocvirk short bearing, pi-film (Friswell et al. 2010, Sec. 5.5; Hamrock, Fundamentals of
  // Fluid Film Lubrication, short-bearing theory):
  //   f = eta Omega R L^3 / (4 c^2) eps sqrt(pi^2 (1 - eps^2) + 16 eps^2) / (1 - eps^2)^2,
  //   attitude angle tan(phi) = pi sqrt(1 - eps^2) / (4 eps).
  const double r = 0.02, l = 0.01, c = 50e-6, eta = 0.01, mass = 10.0, omega = 2 * kPi * 150;
  CaseSpec spec = one_node(mass);
  BearingSpec b;
  b.name = "b";
  b.kind = BearingKind::kJournal;
  b.film.radius = r;
  b.film.length = l;
  b.film.clearance = c;
  b.film.viscosity = eta;
  b.film.model = FilmModelKind::kShort;
  b.film.cavitation = CavitationKind::kGumbel;
  spec.bearings.push_back(b);
  const Model model = build_model(spec);
  ModelWorkspace ws = model.make_workspace();
  const EquilibriumResult eq = solve_equilibrium(model, omega, ws);
  ASSERT_TRUE(eq.converged) << eq.message;
  const double e = std::hypot(eq.state.q(0), eq.state.q(1)) / c;
  const double load = eta * omega * r * l * l * l / (4 * c * c) * e *
                      std::sqrt(kPi * kPi * (1 - e * e) + 16 * e * e) / std::pow(1 - e * e, 2);
  // Equilibrium tolerance 1e-10 on the force balance: 1e-9 relative on the load.
  EXPECT_NEAR(load, mass * 9.81, 1e-9 * mass * 9.81);
  // Angle between the load line (-z) and the journal centre, either side of it.
  const double phi = std::atan2(std::abs(eq.state.q(0)), -eq.state.q(1));
  EXPECT_NEAR(std::tan(phi), kPi * std::sqrt(1 - e * e) / (4 * e), 1e-8);
  EXPECT_GT(-eq.state.q(1), 0.0);  // the journal sinks
}

TEST(Equilibrium, WarmStartedLinearizerEqualsStartFromRest) {
  // EquilibriumLinearizer starts each Newton solve from its previous equilibrium; the result
  // must be the one from rest within the equilibrium tolerance (1e-10 of the load on the
  // force balance: positions to ~1e-10 of the clearance scale, coefficients to ~1e-9 relative).
  CaseSpec spec = one_node(10.0);
  BearingSpec b;
  b.name = "b";
  b.kind = BearingKind::kJournal;
  b.film.radius = 0.02;
  b.film.length = 0.01;
  b.film.clearance = 50e-6;
  b.film.viscosity = 0.01;
  spec.bearings.push_back(b);
  const Model model = build_model(spec);
  EquilibriumLinearizer warm(model);
  for (double speed_hz : {50.0, 80.0, 120.0, 200.0, 400.0}) {
    SCOPED_TRACE(::testing::Message() << speed_hz << " Hz");
    ModelWorkspace ws = model.make_workspace();
    const ModelState rest = equilibrium_state(model, speed_hz, ws);
    const ModelState state = warm.equilibrium(speed_hz);
    EXPECT_LT((state.q - rest.q).norm(), 1e-9 * b.film.clearance);
    const LinearSystem a = linearize(model, rest, ws), w = linearize(model, state, warm.workspace());
    EXPECT_TRUE(Eigen::MatrixXd(w.stiffness).isApprox(Eigen::MatrixXd(a.stiffness), 1e-8));
    EXPECT_TRUE(Eigen::MatrixXd(w.damping).isApprox(Eigen::MatrixXd(a.damping), 1e-8));
  }
  // ... and it must have come from the warm path: from rest only at the first speed.
  EXPECT_EQ(warm.starts().warm, 4);
  EXPECT_EQ(warm.starts().from_rest, 1);
  EXPECT_EQ(warm.starts().fallbacks, 0);
}

TEST(Equilibrium, WarmStartsSucceedOverTheLavalSweep) {
  // The shipped Laval case (Reynolds films 48 x 12, smooth cavitation) over its [campbell]
  // speeds, 50-2000 Hz in 100 steps, swept by run_campbell on two threads with one
  // EquilibriumLinearizer per worker and per refined crossing, as `whirl campbell` does
  // (transient/steady_state_linearizer.cc). Neighbouring speeds differ by <= 40 % here and
  // the equilibrium moves smoothly with speed, so every call but each linearizer's first must
  // converge from the previous equilibrium; a fallback to rest would mean the warm path is
  // broken.
  const Model model = build_model(read_case(WHIRL_SOURCE_DIR "/cases/laval_circular.toml"));
  std::mutex mutex;
  std::vector<std::shared_ptr<EquilibriumLinearizer>> linearizers;
  int calls = 0;
  const LinearizerFactory factory = [&]() -> Linearizer {
    auto l = std::make_shared<EquilibriumLinearizer>(model);
    {
      std::lock_guard<std::mutex> lock(mutex);
      linearizers.push_back(l);
    }
    return [&, l](double speed_hz) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++calls;
      }
      return (*l)(speed_hz);
    };
  };
  CampbellOptions o;
  o.speeds_hz = model.spec.campbell.speeds_hz;
  o.modal.modes = model.spec.campbell.modes;
  o.threads = 2;
  const CampbellResult r = run_campbell(factory, o);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.onset);  // one refined crossing: a third linearizer
  EquilibriumLinearizer::Starts total;
  for (const auto& l : linearizers) {
    total.warm += l->starts().warm;
    total.from_rest += l->starts().from_rest;
    total.fallbacks += l->starts().fallbacks;
  }
  const int n = static_cast<int>(linearizers.size());
  EXPECT_GE(n, 3);
  EXPECT_EQ(total.fallbacks, 0);
  EXPECT_EQ(total.from_rest, n);
  EXPECT_EQ(total.warm, calls - n);
  EXPECT_GT(total.warm, static_cast<int>(o.speeds_hz.size()));  // sweep plus bisection
}

TEST(Equilibrium, FailureNamesTheSpeed) {
  // A free mass with nothing holding it: singular Jacobian.
  const Model model = build_model(one_node(1.0));
  EXPECT_THROW(
      {
        try {
          linearize_at_equilibrium(model, 42.0);
        } catch (const EquilibriumError& e) {
          EXPECT_EQ(e.speed_hz(), 42.0);
          EXPECT_NE(std::string(e.what()).find("42 Hz"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
          throw;
        }
      },
      EquilibriumError);
}

TEST(Equilibrium, FloatingRingPetroffSpeedAndRingSpeedMode) {
  // Unloaded floating ring (no gravity): both films concentric, the Couette torques are
  // Petroff's, T = 2 pi eta R^3 L (omega_outer - omega_inner) / c, and the torque balance on
  // the ring gives w / Omega = A_i / (A_i + A_o), A = R^3 L / c (e.g. Shaw & Nussdorfer 1947;
  // Trippett & Li 1984). Linearized, the ring speed decouples from the lateral motion at the
  // centre: J_R dw' = -2 pi eta (A_i + A_o) dw, an overdamped mode at -2 pi eta (A_i + A_o) / J_R,
  // and the ring angle itself is a rigid-body zero eigenvalue (circular films).
  const double eta = 0.01, j_ring = 2e-6, omega = 2 * kPi * 500;
  CaseSpec spec = one_node(0.5);
  spec.rotor.gravity = {0.0, 0.0};
  BearingSpec b;
  b.name = "ring";
  b.kind = BearingKind::kFloatingRing;
  b.ring_mass = 0.02;
  b.ring_polar_inertia = j_ring;
  for (FilmSpec* f : {&b.inner, &b.outer}) {
    f->viscosity = eta;
    f->model = FilmModelKind::kShort;
    f->cavitation = CavitationKind::kGumbel;
  }
  b.inner.radius = 0.005;
  b.inner.length = 0.005;
  b.inner.clearance = 15e-6;
  b.outer.radius = 0.008;
  b.outer.length = 0.006;
  b.outer.clearance = 40e-6;
  spec.bearings.push_back(b);
  const Model model = build_model(spec);
  ModelWorkspace ws = model.make_workspace();
  const EquilibriumResult eq = solve_equilibrium(model, omega, ws);
  ASSERT_TRUE(eq.converged) << eq.message;
  const double ai = std::pow(0.005, 3) * 0.005 / 15e-6, ao = std::pow(0.008, 3) * 0.006 / 40e-6;
  // Newton converges to the equilibrium tolerance 1e-10 on the ring-speed step.
  EXPECT_NEAR(eq.state.ring_speed(0), omega * ai / (ai + ao), 1e-9 * omega);
  EXPECT_LT(eq.state.q.norm(), 1e-12);

  const LinearSystem s = linearize(model, eq.state, ws);
  ASSERT_EQ(s.ring_angle_dofs.size(), 1u);
  EXPECT_EQ(s.ring_angle_dofs[0], model.num_positions);
  ModalOptions o;
  o.modes = 12;
  const ModalResult r = solve_modes(s, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.rigid_filtered, 1);
  const double ring_mode = -2 * kPi * eta * (ai + ao) / j_ring;
  bool found = false;
  for (const Mode& m : r.modes)
    if (m.frequency_hz == 0.0 && std::abs(m.real_part - ring_mode) < 1e-6 * std::abs(ring_mode))
      found = true;
  EXPECT_TRUE(found) << "ring-speed mode at " << ring_mode << " 1/s";
}

}  // namespace
}  // namespace whirl
