// Numerical failures of the model equilibrium and its linearization at the CLI (issue 16,
// F4): exit 3 with what failed, the bearing and film, and the speed.
#include <gtest/gtest.h>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

void expect_numerical_failure(const CliRun& run, const std::vector<std::string>& needles) {
  EXPECT_EQ(run.exit_code, 3) << run.err;
  for (const std::string& n : needles)
    EXPECT_TRUE(contains(run.err, n)) << "no '" << n << "' in\n" << run.err;
}

// A turbine-ring outer film of vanishing viscosity cannot carry the ring: it closes, in the
// equilibrium's Newton or in a difference step of its Jacobian. Either way the speed, the
// bearing and the film are named.
TEST(CliEquilibriumFailure, ClosedFilmNamesSpeedBearingAndFilm) {
  const CliRun run = run_whirl("modes " + source_case("turbocharger_frb_6lobe.toml") +
                               " --speed 400 --set bearings.0.outer.viscosity=1e-12");
  expect_numerical_failure(run, {"400 Hz", "bearing 'turbine_ring', outer film", "film closes"});
}

// Below the 6-lobe compressor ring's turning point (near 341 Hz on the shipped 48x12 grid)
// there is no static equilibrium with open films: the sweep reports that speed and ring, and
// still computes the speeds above it.
TEST(CliEquilibriumFailure, TurningPointOfTheLobedRingIsNamed) {
  const CliRun run = run_whirl("campbell " + source_case("turbocharger_frb_6lobe.toml") +
                               " --speeds 300,400 --json --quiet");
  expect_numerical_failure(run, {});
  EXPECT_TRUE(contains(run.out, "speed 300 Hz")) << run.out;
  EXPECT_TRUE(contains(run.out, "nearly singular in the speed of the ring of bearing")) << run.out;
  EXPECT_FALSE(contains(run.out, "speed 400 Hz")) << run.out;
}

}  // namespace
}  // namespace whirl::test
