// `whirl cycles`: the JSON keys of README "whirl cycles" on the Laval rotor with short films
// at two speeds above the onset (where the shooting converges: README, Known limits), the
// files of --out, and bad --speeds refused with exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

const std::string kShortFilms =
    " --set bearings.0.film.model=short --set bearings.0.film.cavitation=gumbel"
    " --set bearings.1.film.model=short --set bearings.1.film.cavitation=gumbel";

// At 310 Hz (eps 0.98) a forward difference of the monodromy fails in the massless balance;
// the backward one, restarted with the balance's history, closes the cycle (it failed when a
// failed integration discarded that history). Above the 300 Hz cycle, still stable.
TEST(CliCycles, ConvergesWhereAMonodromyDifferenceFails) {
  const CliRun run = run_whirl("cycles " + source_case("laval_circular.toml") + kShortFilms + " --speeds 300,310 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["cycles"].size(), 2u);
  const auto& c = j["cycles"][1];
  ASSERT_EQ(c["status"], "converged") << c.dump();
  EXPECT_GT(c["max_eps"]["left"].get<double>(), j["cycles"][0]["max_eps"]["left"].get<double>());
  EXPECT_LT(c["max_eps"]["left"].get<double>(), 0.99);
  EXPECT_TRUE(c["stable"].get<bool>());
}

TEST(CliCycles, JsonKeysAndArtifacts) {
  const auto out = std::filesystem::temp_directory_path() / ("whirl_cycles_" + std::to_string(::getpid()));
  const CliRun run = run_whirl("cycles " + source_case("laval_circular.toml") + kShortFilms +
                               " --speeds 290,300 --json --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["cycles"].size(), 2u);
  const auto& c = j["cycles"][0];
  for (const char* key : {"speed_hz", "status", "period_s", "whirl_frequency_hz", "max_eps", "floquet_multipliers",
                          "floquet_exponents_per_s", "stable"})
    EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_EQ(c["status"], "converged") << c.dump();
  EXPECT_TRUE(c["max_eps"].contains("left") && c["max_eps"].contains("right"));
  EXPECT_EQ(c["floquet_multipliers"].size(), c["floquet_exponents_per_s"].size());
  EXPECT_TRUE(c["floquet_multipliers"][0].contains("abs") && c["floquet_multipliers"][0].contains("arg_deg"));
  EXPECT_TRUE(j["hopf"].is_array());  // no onset between 290 and 300 Hz
  EXPECT_NE(j["unbalance"].get<std::string>().find("off"), std::string::npos);
  for (const char* file : {"cycles.json", "cycles.csv", "hopf_branches.csv", "bifurcation_stable.dat", "bifurcation.gp"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  std::filesystem::remove_all(out);
}

TEST(CliCycles, RefusesBadSpeedsBeforeWork) {
  const CliRun run = run_whirl("cycles " + source_case("laval_circular.toml") + " --speeds 300:100:3 --quiet");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--speeds"), std::string::npos) << run.err;
  EXPECT_EQ(run_whirl("cycles " + source_case("laval_circular.toml") + " --quiet").exit_code, 2);
}

}  // namespace
}  // namespace whirl::test
