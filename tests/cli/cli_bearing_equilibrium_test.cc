// `whirl bearing` finds the static equilibrium for every cavitation law on the shipped Laval
// case at 50-800 Hz and on the README's turbocharger ring command (issue 16: each exited 3
// with the force residual stuck at the film's noise, 1e-9 to 1e-7 of the load), and a load
// the film cannot carry is exit 3 naming that load and where the journal ends.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

void expect_all_converged(const std::string& args, size_t points) {
  const CliRun run = run_whirl(args + " --json --quiet");
  EXPECT_EQ(run.exit_code, 0) << args << "\n" << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["points"].size(), points) << args;
  for (const auto& p : j["points"]) EXPECT_EQ(p["status"], "converged") << args << "\n" << p.dump();
}

TEST(CliBearingEquilibrium, LavalEveryLawConvergesFrom50To800Hz) {
  for (const char* law : {"smooth", "reynolds", "gumbel"})
    expect_all_converged("bearing " + source_case("laval_circular.toml") +
                             " --speeds 50,100,200,400,800 --load 12.26"
                             " --set bearings.0.film.cavitation=" + law,
                         5);
}

TEST(CliBearingEquilibrium, ReadmeTurbochargerRingCommandConverges) {
  expect_all_converged("bearing " + source_case("turbocharger_frb_circular.toml") +
                           " --bearing turbine_ring --film outer --speeds 100:600:6 --load 5",
                       6);
}

// The gap grid carries 1e6 N only at eps 0.99997 (the contact limit): exit 3 at that load.
// (A Newton failure's message is checked in tests/unit/bearing_analysis_test.cc.)
TEST(CliBearingEquilibrium, OverloadIsExit3AtTheRequestedLoad) {
  const CliRun run = run_whirl("bearing " + source_case("laval_circular.toml") +
                               " --speeds 50 --load 1e6 --set bearings.0.film.cavitation=reynolds");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  for (const char* part : {"load 1e+06 N: equilibrium at eccentricity ratio 0.9999", "(1 - 0.99) c"})
    EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
}

}  // namespace
}  // namespace whirl::test
