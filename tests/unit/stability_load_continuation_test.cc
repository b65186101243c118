// Unit tests of continue_in_load (stability/load_continuation.h) on a model problem whose
// levels converge only from a start close enough to them: the level sequence (W/16,
// doubling, cut by square-rooting the growth), the stall at a load the problem cannot
// carry, and the failure message naming that level.
#include "stability/load_continuation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace whirl {
namespace {

// x(s) = s; Newton "converges" at level s from a start x0 only if |s - x0| <= reach, and
// never above `limit`.
struct ModelProblem {
  double reach;
  double limit = 2.0;
  std::vector<double> tried{};
  LoadLevel operator()(double scale, const Eigen::VectorXd& start) {
    tried.push_back(scale);
    const bool ok = scale <= limit && std::abs(scale - start(0)) <= reach + 1e-15;
    return {ok, ok ? Eigen::VectorXd::Constant(1, scale) : start, ok ? "" : "too far"};
  }
};

TEST(LoadContinuation, DoublesFromASixteenthWhenEveryLevelConverges) {
  ModelProblem p{1.0};
  const LoadContinuation c = continue_in_load(std::ref(p), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(c.reached, 1.0);
  EXPECT_EQ(c.x(0), 1.0);
  EXPECT_TRUE(c.failure.empty());
  EXPECT_EQ(p.tried, (std::vector<double>{1 / 16.0, 1 / 8.0, 1 / 4.0, 1 / 2.0, 1.0}));
}

TEST(LoadContinuation, CutsTheGrowthWhereALevelFails) {
  // From 1/4 the step to 1/2 (0.25) is too far for reach 0.2; sqrt(2) * 1/4 = 0.354 is not.
  ModelProblem p{0.2};
  const LoadContinuation c = continue_in_load(std::ref(p), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(c.reached, 1.0);
  ASSERT_GE(p.tried.size(), 5u);
  EXPECT_EQ(p.tried[3], 0.5);                          // failed
  EXPECT_DOUBLE_EQ(p.tried[4], 0.25 * std::sqrt(2.0));  // retried closer
}

TEST(LoadContinuation, HalvesTheFirstLevelUntilOneConverges) {
  ModelProblem p{0.02};
  LoadContinuationOptions o;
  o.max_cuts = 30;
  const LoadContinuation c = continue_in_load(std::ref(p), Eigen::VectorXd::Zero(1), o);
  EXPECT_EQ(p.tried[0], 1 / 16.0);
  EXPECT_EQ(p.tried[1], 1 / 32.0);
  EXPECT_EQ(p.tried[2], 1 / 64.0);  // <= 0.02: converged, then grows again
  EXPECT_EQ(c.reached, 1.0);
}

TEST(LoadContinuation, StallsBelowALoadTheProblemCannotCarryAndSaysWhere) {
  ModelProblem p{1.0, 0.6};
  const LoadContinuation c = continue_in_load(std::ref(p), Eigen::VectorXd::Zero(1));
  EXPECT_GT(c.reached, 0.5);
  EXPECT_LE(c.reached, 0.6);
  EXPECT_EQ(c.x(0), c.reached);  // the last converged level's solution
  EXPECT_FALSE(c.last.converged);
  EXPECT_NE(c.failure.find("load continuation stalled at"), std::string::npos) << c.failure;
  EXPECT_NE(c.failure.find("too far"), std::string::npos) << c.failure;
  // Every level above 0.6 fails: 8 cuts allowed, the ninth failure ends the ramp.
  EXPECT_EQ(std::count_if(p.tried.begin(), p.tried.end(), [](double s) { return s > 0.6; }), 9);
}

TEST(LoadContinuation, RejectsOptionsOutOfRange) {
  ModelProblem p{1.0};
  LoadContinuationOptions o;
  o.growth = 1.0;
  EXPECT_THROW(continue_in_load(std::ref(p), Eigen::VectorXd::Zero(1), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace whirl
