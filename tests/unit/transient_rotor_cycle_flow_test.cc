// RotorCycleFlow (transient/rotor_cycle_flow.h) on the Laval rotor with short films: its
// state is the differential part of the run-up's y, the static equilibrium is a fixed point
// of its flow, and a model with an unbalance (not autonomous) is refused.
#include <gtest/gtest.h>

#include "stability/operating_point.h"
#include "support/laval_case.h"
#include "transient/rotor_cycle_flow.h"

namespace whirl {
namespace {

Model laval(bool unbalance) {
  test::LavalCase c;
  c.unbalance = unbalance;
  return build_model(test::laval_case(c));
}

TEST(RotorCycleFlow, StateIsThePositionsAndTheDiskVelocities) {
  const Model model = laval(false);
  const RotorCycleFlow flow(model, 150.0);
  // 3 nodes x (y, z) positions; velocities only of the disk (the journals are massless).
  EXPECT_EQ(flow.dimension(), 8);
  const int disk_y = model.rotor.nodes[1].first_dof, journal_y = model.rotor.nodes[0].first_dof;
  EXPECT_GE(flow.velocity_component(disk_y), 0);
  EXPECT_EQ(flow.velocity_component(journal_y), -1);
  ModelState s = model.rest_state();
  s.q(disk_y) = 1e-6;
  s.v(disk_y) = 2e-3;
  const Eigen::VectorXd x = flow.reduce(s);
  EXPECT_EQ(x(flow.position_component(disk_y)), 1e-6);
  EXPECT_EQ(x(flow.velocity_component(disk_y)), 2e-3);
  EXPECT_EQ(flow.expand(x).v(disk_y), 2e-3);
}

TEST(RotorCycleFlow, EquilibriumIsAFixedPoint) {
  const Model model = laval(false);
  RotorCycleFlow flow(model, 150.0);
  ModelWorkspace ws = model.make_workspace();
  const Eigen::VectorXd x0 = flow.reduce(equilibrium_state(model, 150.0, ws));
  Eigen::VectorXd x_end, rate;
  flow.advance(x0, 0.01, x_end, rate);
  // Equilibrium tolerance 1e-10 of the load and IDA's rtol 1e-9: far below 1e-6 of c.
  EXPECT_LT((x_end - x0).cwiseQuotient(flow.scale()).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_LT(rate.cwiseQuotient(flow.scale()).lpNorm<Eigen::Infinity>() * 0.01, 1e-6);
}

TEST(RotorCycleFlow, RefusesAModelWithUnbalance) {
  const Model model = laval(true);
  EXPECT_THROW(RotorCycleFlow(model, 150.0), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
