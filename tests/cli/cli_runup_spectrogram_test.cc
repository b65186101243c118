// The run-up's spectrogram figure for speed profiles other than a ramp up: a run-down's speed
// axis spans its lowest to its highest speed (it was [start:highest], empty for a run-down,
// and gnuplot refused it), and a run at one constant speed is drawn over time. Short
// 0.3 s runs of the rigid rotor in short bearings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

// The spectrogram.gp of `whirl runup` from start_hz to end_hz; gnuplot's failure would be
// reported on stderr.
std::string spectrogram_script(double start_hz, double end_hz, const std::string& tag) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("whirl_runup_spectrogram_" + std::to_string(::getpid()) + "_" + tag);
  const CliRun run = run_whirl("runup " + source_case("rigid_rotor_short_bearing.toml") +
                               " --set runup.speed_start=" + std::to_string(start_hz) +
                               " --set runup.speed_end=" + std::to_string(end_hz) +
                               " --set runup.duration=0.3 --quiet --out " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("gnuplot failed"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::exists(out / "spectrogram.png")) << run.err;
  return read_file(out / "spectrogram.gp");
}

TEST(CliRunupSpectrogram, RunDownSpansItsSpeeds) {
  const std::string gp = spectrogram_script(215.0, 200.0, "down");
  EXPECT_NE(gp.find("set xlabel 'shaft speed [Hz]'"), std::string::npos) << gp;
  // Windows of 0.1 s: mean speeds from about 210 Hz down to about 205 Hz.
  const auto at = gp.find("set xrange [");
  ASSERT_NE(at, std::string::npos) << gp;
  const double low = std::stod(gp.substr(at + 12));
  const double high = std::stod(gp.substr(gp.find(':', at) + 1));
  EXPECT_LT(low, high);
  EXPECT_GT(low, 200.0);
  EXPECT_LT(high, 215.0);
}

TEST(CliRunupSpectrogram, ConstantSpeedIsDrawnOverTime) {
  const std::string gp = spectrogram_script(215.0, 215.0, "constant");
  EXPECT_NE(gp.find("set xlabel 'time [s]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'+' u 1:(215):"), std::string::npos) << gp;  // 1X at the run's speed
}

}  // namespace
}  // namespace whirl::test
