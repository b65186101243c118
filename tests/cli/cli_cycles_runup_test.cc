// `whirl cycles --runup DIR`: the run-up envelope read from DIR/runup.csv and overlaid on the
// bifurcation diagram (the largest eps of each film per speed bin, against a synthetic series
// whose maxima are known), bad run-up directories refused with exit 2 before the work, and
// the equilibrium drawn at its own eccentricity (against `whirl bearing`'s static solution).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "support/cli_run.h"
#include "support/short_bearing_stability.h"

namespace whirl::test {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string rigid_case() { return source_case("rigid_rotor_short_bearing.toml"); }

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Rows "speed, eps" of one index block of a gnuplot data file (comments skipped).
std::vector<std::vector<double>> block(const fs::path& path, int index) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  int blanks = 0, current = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("#")) continue;
    if (line.empty()) {
      if (++blanks == 2) ++current;
      continue;
    }
    blanks = 0;
    if (current != index) continue;
    std::istringstream s(line);
    std::vector<double> row;
    for (double x; s >> x;) row.push_back(x);
    rows.push_back(row);
  }
  return rows;
}

TEST(CliCyclesRunup, EnvelopeIsTheLargestEpsPerSpeedBin) {
  const fs::path runup = temp_dir("runup_in"), out = temp_dir("cycles_out");
  // A run-down from 200 to 100 Hz: eps 0.1 everywhere except 0.5 at one sample near 150 Hz;
  // the 100 bins of 1 Hz each hold 10 samples.
  std::string csv = "time [s],speed [Hz],journal.y [m],bearing.eps [1]\n";
  for (int i = 0; i <= 1000; ++i) {
    const double speed = 200.0 - 0.1 * i;
    csv += std::to_string(0.001 * i) + "," + std::to_string(speed) + ",0," + (i == 503 ? "0.5" : "0.1") + "\n";
  }
  write_text(runup / "runup.csv", csv);
  const CliRun run = run_whirl("cycles " + rigid_case() + " --speeds 170,180 --quiet --runup " + runup.string() +
                               " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::vector<double>> envelope = block(out / "runup_envelope.dat", 0);
  ASSERT_EQ(envelope.size(), 100u);
  int peaks = 0;
  for (const auto& row : envelope) {
    ASSERT_EQ(row.size(), 2u);
    if (std::abs(row[0] - 149.75) < 0.5) {
      EXPECT_DOUBLE_EQ(row[1], 0.5) << row[0];
      ++peaks;
    } else {
      EXPECT_DOUBLE_EQ(row[1], 0.1) << row[0];
    }
  }
  EXPECT_EQ(peaks, 1);
  EXPECT_NE(read_file(out / "bifurcation.gp").find("runup_envelope.dat"), std::string::npos);
  fs::remove_all(runup);
  fs::remove_all(out);
}

TEST(CliCyclesRunup, RefusesABadRunupDirectoryBeforeWork) {
  const fs::path runup = temp_dir("runup_bad"), out = temp_dir("cycles_bad_out");
  const std::string base = "cycles " + rigid_case() + " --speeds 170,180 --quiet --out " + out.string() + " --runup ";
  const CliRun missing_dir = run_whirl(base + (runup / "nothing").string());
  EXPECT_EQ(missing_dir.exit_code, 2);
  EXPECT_NE(missing_dir.err.find("--runup"), std::string::npos) << missing_dir.err;
  const CliRun missing_file = run_whirl(base + runup.string());
  EXPECT_EQ(missing_file.exit_code, 2);
  EXPECT_NE(missing_file.err.find((runup / "runup.csv").string()), std::string::npos) << missing_file.err;
  write_text(runup / "runup.csv", "time [s],journal.y [m]\n0,0\n");
  const CliRun columns = run_whirl(base + runup.string());
  EXPECT_EQ(columns.exit_code, 2);
  EXPECT_NE(columns.err.find("runup.csv:1:1"), std::string::npos) << columns.err;
  EXPECT_NE(columns.err.find("speed [Hz]"), std::string::npos) << columns.err;
  write_text(runup / "runup.csv", "time [s],speed [Hz],bearing.eps [1]\n0,100,0.1\n0.1,101,x\n");
  const CliRun value = run_whirl(base + runup.string());
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_NE(value.err.find("runup.csv:3:9"), std::string::npos) << value.err;
  EXPECT_FALSE(fs::exists(out / "cycles.json")) << "refused after the work";
  const CliRun no_out = run_whirl("cycles " + rigid_case() + " --speeds 170,180 --quiet --runup " + runup.string());
  EXPECT_EQ(no_out.exit_code, 2);
  fs::remove_all(runup);
  fs::remove_all(out);
}

// The equilibrium's bar at its eccentricity: the Ocvirk short bearing's static eccentricity
// under the journal's weight at the same speed (closed form, Friswell et al. 2010, Sec. 5.5).
TEST(CliCyclesRunup, EquilibriumIsDrawnAtItsEccentricity) {
  const fs::path out = temp_dir("cycles_eq_out");
  const CliRun run = run_whirl("cycles " + rigid_case() + " --speeds 150,170 --quiet --json --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const std::vector<std::vector<double>> stable = block(out / "bifurcation_equilibrium.dat", 0);
  ASSERT_EQ(stable.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const double eps = j["equilibrium"][k]["eps"]["bearing"].get<double>();
    EXPECT_NEAR(stable[k][1], eps, 1e-6);
    const double omega = 2.0 * std::numbers::pi * stable[k][0];
    EXPECT_NEAR(eps, static_eccentricity(ShortBearingGeometry{}, omega, kRotorMass * kGravity), 1e-6);
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace whirl::test
