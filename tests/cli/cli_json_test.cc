// `--json` prints exactly one JSON document on stdout with the keys of docs/design.md §5, and the
// Campbell result of the shipped Jeffcott case carries its closed-form onset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

nlohmann::json run_json(const std::string& args) {
  const CliRun run = run_whirl(args + " --json --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return nlohmann::json::parse(run.out);  // throws (test fails) unless exactly one document
}

void expect_keys(const nlohmann::json& j, const std::vector<std::string>& keys) {
  for (const auto& k : keys) EXPECT_TRUE(j.contains(k)) << "missing key " << k << " in " << j.dump();
}

TEST(CliJson, CampbellKeysAndClosedFormOnset) {
  const auto j = run_json("campbell " + source_case("jeffcott_cross_coupled.toml"));
  expect_keys(j, {"speeds_hz", "modes", "onset", "crossings"});
  ASSERT_FALSE(j["modes"].empty());
  expect_keys(j["modes"][0], {"id", "frequency_hz", "real_part", "damping_ratio", "whirl", "label", "labels"});
  ASSERT_TRUE(j["onset"].is_object());
  expect_keys(j["onset"], {"speed_hz", "frequency_hz", "mode_id", "label"});
  expect_keys(j["crossings"][0], {"speed_hz", "frequency_hz", "mode_id", "to"});
  // Case header: m = 10 kg, k = 1e6 N/m, c = 100 N s/m, q = 10 N s/m: Omega = c omega_n / q.
  const double onset_hz = 100.0 * std::sqrt(1e6 / 10.0) / 10.0 / (2.0 * std::numbers::pi);
  EXPECT_NEAR(j["onset"]["speed_hz"].get<double>(), onset_hz, 1e-6 * onset_hz);
  EXPECT_EQ(j["crossings"][0]["to"], "unstable");
}

TEST(CliJson, ModesKeys) {
  const auto j = run_json("modes " + source_case("jeffcott_cross_coupled.toml") + " --speed 100");
  expect_keys(j, {"speed_hz", "modes", "stable"});
  ASSERT_EQ(j["modes"].size(), 2u);
  expect_keys(j["modes"][0], {"frequency_hz", "real_part", "damping_ratio", "log_decrement", "whirl", "label"});
  // One node on a linear bearing: no journal pair, no shaft strain, no ring.
  EXPECT_EQ(j["modes"][0]["label"], "none");
  EXPECT_TRUE(j["stable"].get<bool>());
  // Below the onset the forward and backward modes straddle omega_n = 50.33 Hz.
  EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(), 50.33, 0.5);
}

TEST(CliJson, BearingKeys) {
  const auto j = run_json("bearing " + source_case("laval_circular.toml") +
                          " --speeds 100,400 --load 12.26 --set bearings.0.film.model=short"
                          " --set bearings.0.film.cavitation=gumbel");
  ASSERT_EQ(j["points"].size(), 2u);
  expect_keys(j["points"][0], {"speed_hz", "load_n", "eccentricity_ratio", "attitude_angle_deg",
                               "sommerfeld_number", "max_pressure_pa", "friction_torque_nm",
                               "stiffness", "damping"});
  EXPECT_EQ(j["points"][1]["stiffness"].size(), 2u);
}

TEST(CliJson, CheckPrintsOneDocument) {
  const auto j = run_json("check " + source_case("turbocharger_frb_circular.toml"));
  EXPECT_EQ(j["rings"].get<int>(), 2);
}

}  // namespace
}  // namespace whirl::test
