// Every case shipped in cases/ is valid: `whirl check` accepts it and builds its model.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

TEST(ShippedCases, EveryCaseChecks) {
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WHIRL_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".toml") continue;
    ++cases;
    const CliRun run = run_whirl("check --quiet " + entry.path().string());
    EXPECT_EQ(run.exit_code, 0) << entry.path() << "\n" << run.err;
  }
  EXPECT_GE(cases, 6);
}

// Every shipped case runs its Campbell sweep (on 5 of its speeds) without a numerical failure.
TEST(ShippedCases, EveryCaseRunsItsCampbellSweep) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WHIRL_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".toml") continue;
    const CliRun run = run_whirl("campbell --quiet " + entry.path().string() + " --set campbell.speeds.count=5");
    EXPECT_EQ(run.exit_code, 0) << entry.path() << "\n" << run.err;
  }
}

}  // namespace
}  // namespace whirl::test
