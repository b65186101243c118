// Unit tests of the [runup.perturbation] reader (src/io/runup_reader.cc): its keys, their
// defaults (off without the section), node names resolved, and bad values reported with
// file:line:col, key, value and expectation.
#include <gtest/gtest.h>

#include "io/case_reader.h"
#include "io/input_error.h"
#include "support/small_case_text.h"

namespace whirl {
namespace {

const std::string kCase = test::kSmallCase + R"([runup]
profile = "linear"
speed_start = 10
speed_end = 100
duration = 1.0
)";

using test::problems_of;

TEST(RunupReader, PerturbationIsOffWithoutItsSection) {
  const CaseSpec c = read_case_string(kCase, "case.toml");
  EXPECT_FALSE(c.runup.perturbation.given);
  EXPECT_FALSE(c.runup.perturbation.enabled);
  EXPECT_FALSE(c.runup.perturbation.level_given);  // the load-scaled default applies
}

TEST(RunupReader, PerturbationKeys) {
  const CaseSpec c = read_case_string(kCase + R"([runup.perturbation]
level = 0.5
band = ["20 Hz", 400]
line_spacing = 0.5
seed = 42
nodes = ["disk"]
)", "case.toml");
  const PerturbationSpec& p = c.runup.perturbation;
  EXPECT_TRUE(p.given);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.level, 0.5);
  EXPECT_EQ(p.band_low_hz, 20.0);
  EXPECT_EQ(p.band_high_hz, 400.0);
  EXPECT_EQ(p.line_spacing_hz, 0.5);
  EXPECT_EQ(p.seed, 42u);
  EXPECT_EQ(p.nodes, (std::vector<int>{1}));
}

TEST(RunupReader, BadPerturbationValuesAreReported) {
  const auto p = problems_of(kCase + "[runup.perturbation]\nband = [400, 20]\nnodes = [\"shaft\"]\n");
  ASSERT_EQ(p.size(), 2u) << ::testing::PrintToString(p);
  EXPECT_EQ(p[0].rfind("case.toml:28:8: runup.perturbation.band = [400, 20]; expected [low, high] with high > low", 0),
            0u) << p[0];
  EXPECT_NE(p[1].find("runup.perturbation.nodes[0] = \"shaft\"; expected a node name or an x position"),
            std::string::npos) << p[1];
}

}  // namespace
}  // namespace whirl
