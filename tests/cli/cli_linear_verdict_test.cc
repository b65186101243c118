// The stability verdicts of `campbell` and `modes` from the CLI probe of 2026-12-25: an onset
// refined whatever the speed grid, undamped rotors neutral (not unstable from round-off),
// and equilibria at the films' contact limit flagged as `bearing` fails them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

nlohmann::json run_json(const std::string& args) {
  const CliRun run = run_whirl(args + " --json --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

// On 6 speeds the tracked mode is lost between 160 and 270 Hz (it "appeared" unstable at
// 270 Hz, once reported as the onset); the verdict change is bisected on the spectral
// abscissa to the onset of the case's own 25-speed grid, 207.18 Hz (README).
TEST(CliLinearVerdict, CoarseGridOnsetIsRefined) {
  const auto coarse = run_json("campbell " + source_case("laval_circular.toml") + " --speeds 50:600:6");
  const auto fine = run_json("campbell " + source_case("laval_circular.toml"));
  ASSERT_TRUE(coarse["onset"].is_object() && fine["onset"].is_object());
  const double onset = fine["onset"]["speed_hz"].get<double>();
  EXPECT_NEAR(onset, 207.18, 0.01);
  EXPECT_NEAR(coarse["onset"]["speed_hz"].get<double>(), onset, 1e-6 * onset);
  EXPECT_TRUE(coarse["onset"]["refined"].get<bool>());
  EXPECT_EQ(coarse["onset"]["refined_on"], "spectral_abscissa");
  // The rigid rotor on 4 speeds: Lund's short-bearing onset, 184.457 Hz (tests/validation/
  // stability_lund_short_bearing_test.cc reproduces it to 1e-7).
  const auto rigid = run_json("campbell " + source_case("rigid_rotor_short_bearing.toml") +
                              " --speeds 100:400:4");
  EXPECT_NEAR(rigid["onset"]["speed_hz"].get<double>(), 184.457, 1e-3);
}

// A 10 kg node on an undamped tabulated bearing: every eigenvalue is imaginary up to
// round-off, which is neutral, not growth.
TEST(CliLinearVerdict, UndampedRotorIsNotUnstable) {
  const std::string file = write_case("undamped.toml", R"(
[case]
name = "undamped"
[rotor]
gravity = [0.0, 0.0]
[[rotor.nodes]]
name = "disk"
x = 0.0
mass = "10 kg"
[[bearings]]
name = "b"
at = "disk"
type = "linear"
[bearings.table]
speeds = [10, 110]
stiffness = [ [[1e6, 0], [0, 1e6]], [[4e6, 0], [0, 4e6]] ]
[campbell]
modes = 2
)");
  EXPECT_TRUE(run_json("modes " + file + " --speed 5")["stable"].get<bool>());
  const auto c = run_json("campbell " + file + " --speeds 1:200:5");
  EXPECT_TRUE(c["onset"].is_null());
  EXPECT_TRUE(c["crossings"].empty());
}

// 3000 kg on the rigid rotor's journal at 1 Hz runs at eps 0.998: `bearing` stops there
// with eccentricity_limit; `modes` and `campbell` still linearize but flag the film.
TEST(CliLinearVerdict, ContactLimitIsFlagged) {
  const std::string heavy = source_case("rigid_rotor_short_bearing.toml") + " --set rotor.nodes.0.mass=3000";
  const auto m = run_json("modes " + heavy + " --speed 1");
  ASSERT_EQ(m["near_contact"].size(), 1u);
  EXPECT_NE(m["near_contact"][0].get<std::string>().find("eccentricity ratio 0.99"), std::string::npos);
  const CliRun text = run_whirl("modes " + heavy + " --speed 1");
  EXPECT_NE(text.err.find("warning: linearized at the contact limit"), std::string::npos) << text.err;
  const auto c = run_json("campbell " + heavy + " --speeds 1,2");
  EXPECT_EQ(c["near_contact"].size(), 2u);
  EXPECT_TRUE(run_json("modes " + source_case("rigid_rotor_short_bearing.toml") + " --speed 150")["near_contact"].empty());
}

}  // namespace
}  // namespace whirl::test
