// Unit tests of src/model/model.cc: the bearing-load sum over all bearings or a chosen set,
// and the check of a state's sizes.
#include "model/model.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "support/laval_case.h"

namespace whirl {
namespace {

// The Laval rotor in two isotropic linear bearings of different stiffness, journals displaced.
struct Displaced {
  Model model;
  ModelState state;
};

Displaced displaced_laval() {
  const std::string left = test::laval_linear_bearing(2e6 * Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero());
  const std::string right = test::laval_linear_bearing(5e6 * Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero());
  Displaced d{build_model(test::laval_case({.name = "laval-linear", .left_bearing = left, .right_bearing = right})),
              {}};
  d.state = d.model.rest_state();
  d.state.q(d.model.bearings[0].dofs[0]) = 1e-6;
  d.state.q(d.model.bearings[1].dofs[1]) = -2e-6;
  return d;
}

TEST(Model, BearingLoadsOfAChosenSetAddOnlyThoseBearings) {
  Displaced d = displaced_laval();
  ModelWorkspace ws = d.model.make_workspace();
  const auto loads = [&](const std::vector<bool>* include) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(d.model.num_positions), torque = Eigen::VectorXd::Zero(0);
    if (include)
      d.model.add_bearing_loads(d.state, ws, f, torque, *include);
    else
      d.model.add_bearing_loads(d.state, ws, f, torque);
    return f;
  };
  const std::vector<bool> both{true, true}, left{true, false}, none{false, false};
  const Eigen::VectorXd all = loads(nullptr), only_left = loads(&left);
  EXPECT_EQ(loads(&both), all);
  EXPECT_EQ(loads(&none), Eigen::VectorXd::Zero(d.model.num_positions));
  EXPECT_DOUBLE_EQ(only_left(d.model.bearings[0].dofs[0]), -2e6 * 1e-6);
  EXPECT_EQ(only_left(d.model.bearings[1].dofs[1]), 0.0);
  EXPECT_DOUBLE_EQ(all(d.model.bearings[1].dofs[1]), 5e6 * 2e-6);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(d.model.num_positions), torque;
  EXPECT_THROW(d.model.add_bearing_loads(d.state, ws, f, torque, std::vector<bool>{true}), std::invalid_argument);
}

TEST(Model, StateOfTheWrongSizeIsRejectedNamingTheCaller) {
  const Displaced d = displaced_laval();
  EXPECT_NO_THROW(check_state_sizes(d.model, d.state, "test"));
  ModelState s = d.state;
  s.v.resize(1);
  try {
    check_state_sizes(d.model, s, "linearize");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string expected = fmt::format(
        "linearize: state has q {0}, v 1, ring_speed 0, ring_angle 0 entries; expected {0} positions and 0 rings",
        d.model.num_positions);
    EXPECT_EQ(e.what(), expected);
  }
}

}  // namespace
}  // namespace whirl
