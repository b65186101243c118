// `[verify] unbalance`: verify's run-up leaves the rotor's unbalance out by default (the
// autonomous system the Campbell sweep linearizes) and keeps it with unbalance = true; the
// JSON says which. Checked on the Laval rotor's first 0.3 s at 100 Hz (short films): the
// unbalance (10e-6 kg m, 3.9 N at 100 Hz on a 6e6 N/m shaft) drives a 1X disk orbit of
// about 1e-6 m, the seed alone one of about 1e-8 m.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

struct Verified {
  nlohmann::json summary;
  double disk_y_range = 0.0;  // m, max - min of disk.y over the last 0.1 s
};

Verified verify_start(const std::string& unbalance) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("whirl_verify_unbalance_" + std::to_string(::getpid()) + "_" + unbalance);
  const std::string films =
      " --set bearings.0.film.model=short --set bearings.0.film.cavitation=gumbel"
      " --set bearings.1.film.model=short --set bearings.1.film.cavitation=gumbel";
  const CliRun run = run_whirl("verify " + source_case("laval_circular.toml") + films +
                               " --set runup.duration=0.3 --set 'campbell.speeds={from=100,to=400,count=4}'"
                               " --set verify.unbalance=" + unbalance + " --json --quiet --out " + out.string());
  EXPECT_FALSE(run.out.empty()) << run.err;
  Verified v{nlohmann::json::parse(run.out)};
  std::istringstream csv(read_file(out / "runup.csv"));
  std::string line;
  std::getline(csv, line);  // header: time, speed, journal_left.y, journal_left.z, disk.y, ...
  double lo = 1.0, hi = -1.0;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    if (row.size() < 5 || row[0] < 0.2) continue;
    lo = std::min(lo, row[4]);
    hi = std::max(hi, row[4]);
  }
  v.disk_y_range = hi - lo;
  std::filesystem::remove_all(out);
  return v;
}

TEST(CliVerifyUnbalance, RunupLeavesTheUnbalanceOutUnlessAsked) {
  const Verified without = verify_start("false"), with = verify_start("true");
  EXPECT_FALSE(without.summary["unbalance"].get<bool>());
  EXPECT_TRUE(with.summary["unbalance"].get<bool>());
  EXPECT_GT(with.disk_y_range, 1e-6);
  EXPECT_LT(without.disk_y_range, 0.05 * with.disk_y_range);
}

}  // namespace
}  // namespace whirl::test
