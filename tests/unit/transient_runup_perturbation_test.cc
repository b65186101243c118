// Unit tests of RunupPerturbation (transient/runup_perturbation.h): the mean square of the
// force over one period 1/df equals level^2 x band width (one-sided spectral level), it acts
// only on the chosen nodes, the same seed gives the same force, another seed another one,
// and a disabled spec none.
#include "transient/runup_perturbation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/model.h"
#include "support/journal_case.h"
#include "support/short_bearing_stability.h"

namespace whirl {
namespace {

Model journal_model() {
  CaseSpec spec = test::journal_in_bearing(10.0, test::short_bearing(test::ShortBearingGeometry{}, 0));
  NodeSpec disk;
  disk.name = "disk";
  disk.x = 0.5;
  disk.mass = 1.0;
  spec.rotor.nodes.push_back(disk);
  return build_model(spec);
}

PerturbationSpec spec(double level, std::uint64_t seed) {
  PerturbationSpec p;
  p.enabled = true;
  p.level = level;
  p.level_given = true;
  p.band_low_hz = 10.0;
  p.band_high_hz = 110.0;
  p.line_spacing_hz = 0.5;
  p.seed = seed;
  return p;
}

TEST(RunupPerturbation, MeanSquareIsLevelSquaredTimesBandWidth) {
  const Model model = journal_model();
  const RunupPerturbation p(model, spec(2e-3, 1));
  ASSERT_EQ(p.lines(), 200);
  ASSERT_EQ(p.dofs(), (std::vector<int>{0, 1}));  // the bearing's journal only
  // Over one period 1 / df = 2 s the lines are orthogonal: mean square = lines x A^2 / 2.
  const int n = 20000;
  double sum = 0.0;
  Eigen::VectorXd f(model.num_positions);
  for (int i = 0; i < n; ++i) {
    f.setZero();
    p.add(2.0 * i / n, f);
    sum += f(0) * f(0);
    EXPECT_EQ(f(2), 0.0);
    EXPECT_EQ(f(3), 0.0);
  }
  EXPECT_NEAR(sum / n, 2e-3 * 2e-3 * 100.0, 1e-9 * 2e-3 * 2e-3 * 100.0);
}

TEST(RunupPerturbation, SameSeedSameForceOtherSeedOtherForce) {
  const Model model = journal_model();
  const RunupPerturbation a(model, spec(1e-3, 5)), b(model, spec(1e-3, 5)), c(model, spec(1e-3, 6));
  Eigen::VectorXd fa = Eigen::VectorXd::Zero(model.num_positions), fb = fa, fc = fa;
  a.add(0.123, fa);
  b.add(0.123, fb);
  c.add(0.123, fc);
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa(0), fc(0));
  EXPECT_NE(fa(0), fa(1));  // y and z independently phased
}

TEST(RunupPerturbation, NamedNodesAndDisabled) {
  const Model model = journal_model();
  PerturbationSpec s = spec(1e-3, 1);
  s.nodes = {1};
  EXPECT_EQ(RunupPerturbation(model, s).dofs(), (std::vector<int>{2, 3}));
  s.enabled = false;
  EXPECT_TRUE(RunupPerturbation(model, s).empty());
}

}  // namespace
}  // namespace whirl
