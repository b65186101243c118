// Unit tests of transient/steady_state_linearizer.h: about the equilibrium the factory's
// linearizers are stability/'s EquilibriumLinearizer; about the transient steady state they
// linearize about the settled state, which for the Laval rotor in short films (paper App.
// A.1, 150 Hz, below its onset) is the equilibrium without unbalance and moves with the
// case's 10e-6 kg m unbalance; the options follow the case's [campbell] section.
#include "transient/steady_state_linearizer.h"

#include <gtest/gtest.h>

#include "model/model.h"
#include "support/laval_case.h"

namespace whirl {
namespace {

Model laval_in_films(bool unbalance) {
  return build_model(test::laval_case({.name = "laval-films", .unbalance = unbalance}));
}

// Largest entry of |a - b| relative to the largest entry of |a|.
double relative_difference(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  return Eigen::MatrixXd(a - b).cwiseAbs().maxCoeff() / Eigen::MatrixXd(a).cwiseAbs().maxCoeff();
}

TEST(SteadyStateLinearizer, OptionsFollowTheCampbellSection) {
  CampbellSpec campbell;
  campbell.linearize_about = OperatingPoint::kTransient;
  campbell.settle_time = 0.7;
  campbell.penalty_stiffness = 3e11;
  const SteadyStateLinearizerOptions o = linearizer_options(campbell);
  EXPECT_EQ(o.about, OperatingPoint::kTransient);
  EXPECT_EQ(o.settle_time, 0.7);
  EXPECT_EQ(o.operating_point.linearize.penalty_stiffness, 3e11);
}

TEST(SteadyStateLinearizer, AboutTheEquilibriumItIsTheEquilibriumLinearizer) {
  const Model model = laval_in_films(true);
  const SteadyStateLinearizerOptions options = linearizer_options(model.spec.campbell);
  const LinearSystem made = make_linearizer(model, options)()(150.0);
  const LinearSystem direct = EquilibriumLinearizer(model, options.operating_point)(150.0);
  EXPECT_EQ(relative_difference(made.stiffness, direct.stiffness), 0.0);
  EXPECT_EQ(relative_difference(made.damping, direct.damping), 0.0);
}

// The stiffness about the equilibrium and about the transient steady state (0.2 s settled)
// at 150 Hz, the largest difference relative to the largest entry.
double transient_against_equilibrium(const Model& model) {
  SteadyStateLinearizerOptions options = linearizer_options(model.spec.campbell);
  options.settle_time = 0.2;
  const LinearSystem equilibrium = make_linearizer(model, options)()(150.0);
  options.about = OperatingPoint::kTransient;
  return relative_difference(equilibrium.stiffness, make_linearizer(model, options)()(150.0).stiffness);
}

TEST(SteadyStateLinearizer, TransientSteadyStateIsTheEquilibriumWithoutUnbalance) {
  // Started at the equilibrium, the state stays there to the integrator's tolerance.
  EXPECT_LT(transient_against_equilibrium(laval_in_films(false)), 1e-4);
}

TEST(SteadyStateLinearizer, UnbalanceMovesTheTransientSteadyState) {
  const Model model = laval_in_films(true);
  // 8.9 N of unbalance force at 150 Hz against a 12 N static load per journal.
  EXPECT_GT(transient_against_equilibrium(model), 1e-2);

  const SteadyStateLinearizerOptions options = linearizer_options(model.spec.campbell);
  EquilibriumLinearizer equilibria(model, options.operating_point);
  const SteadyStateResult state =
      transient_steady_state(model, 150.0, equilibria.equilibrium(150.0), 0.2);
  ASSERT_EQ(state.status, RunupStatus::kCompleted) << state.message;
  EXPECT_NEAR(state.state.shaft_speed, 2.0 * 3.141592653589793 * 150.0, 1e-9);
}

}  // namespace
}  // namespace whirl
