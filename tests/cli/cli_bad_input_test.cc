// Every kind of bad input ends with exit code 2 and a message naming file:line:column and
// the key (docs/design.md §3, §5).
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

// A valid Jeffcott case; each test breaks one line of it.
const std::string kValid = R"([case]
name = "t"
[rotor]
gravity = [0.0, 0.0]
[[rotor.nodes]]
name = "disk"
x = 0.0
mass = 10.0
[[bearings]]
name = "b"
at = "disk"
type = "linear"
stiffness = [[1e6, 0.0], [0.0, 1e6]]
damping = [[100.0, 0.0], [0.0, 100.0]]
[campbell]
speeds = { from = 10, to = 100, count = 3 }
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Runs `whirl check` on the case and expects exit 2 with "FILE:LINE:COL:" and each needle.
void expect_bad_input(const std::string& name, const std::string& text, int line,
                      const std::vector<std::string>& needles) {
  const std::string path = write_case(name, text);
  const CliRun run = run_whirl("check " + path);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find(path + ":" + std::to_string(line) + ":"), std::string::npos)
      << "expected " << path << ":" << line << ": in\n" << run.err;
  for (const auto& needle : needles) EXPECT_NE(run.err.find(needle), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(CliBadInput, ValidCaseChecksClean) {
  const std::string path = write_case("valid", kValid);
  const CliRun run = run_whirl("check " + path);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::filesystem::remove(path);
}

TEST(CliBadInput, MissingFile) {
  const CliRun run = run_whirl("check /nonexistent/case.toml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/case.toml"), std::string::npos) << run.err;
}

TEST(CliBadInput, TomlSyntaxError) {
  expect_bad_input("syntax", replace(kValid, "mass = 10.0", "mass = = 10.0"), 8, {});
}

TEST(CliBadInput, WrongType) {
  expect_bad_input("type", replace(kValid, "mass = 10.0", "mass = [1, 2]"), 8, {"mass"});
}

TEST(CliBadInput, NegativeMass) {
  expect_bad_input("negative", replace(kValid, "mass = 10.0", "mass = -10.0"), 8, {"mass", "-10"});
}

TEST(CliBadInput, ZeroLength) {
  const std::string shaft = R"([materials.steel]
youngs_modulus = 2.1e11
density = 7850
[[rotor.shaft]]
from = 0.0
to = 0.0
elements = 2
outer_diameter = "10 mm"
material = "steel"
)";
  const std::string text = replace(kValid, "[[rotor.nodes]]", shaft + "[[rotor.nodes]]");
  expect_bad_input("zero_length", text, 10, {"to"});
}

TEST(CliBadInput, UnknownKeyWithSuggestion) {
  expect_bad_input("unknown_key", replace(kValid, "mass = 10.0", "mas = 10.0"), 8,
                   {"mas", "did you mean"});
}

TEST(CliBadInput, UnknownUnit) {
  expect_bad_input("unknown_unit", replace(kValid, "mass = 10.0", "mass = \"10 furlongs\""), 8,
                   {"mass", "furlongs"});
}

TEST(CliBadInput, UnitOfWrongDimension) {
  expect_bad_input("wrong_dimension", replace(kValid, "mass = 10.0", "mass = \"10 mm\""), 8,
                   {"mass", "mm"});
}

TEST(CliBadInput, NodeThatDoesNotExist) {
  expect_bad_input("no_node", replace(kValid, "at = \"disk\"", "at = \"dsk\""), 11,
                   {"dsk", "disk"});
}

TEST(CliBadInput, EmptyRotor) {
  const std::string text = R"([case]
name = "empty"
[rotor]
gravity = [0.0, 0.0]
)";
  const std::string path = write_case("empty", text);
  const CliRun run = run_whirl("check " + path);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(path + ":"), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(CliBadInput, AllProblemsOfAFileAreReported) {
  std::string text = replace(kValid, "mass = 10.0", "mass = -1.0");
  text = replace(text, "count = 3", "count = 0");
  const std::string path = write_case("two_problems", text);
  const CliRun run = run_whirl("check " + path);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(path + ":8:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(path + ":16:"), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(CliBadInput, BadSetOverrideNamesTheArgument) {
  const std::string path = write_case("set", kValid);
  const CliRun run = run_whirl("check " + path + " --set rotor.nodes.0.mass=-3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--set"), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(CliBadInput, UnknownOptionIsBadInput) {
  const CliRun run = run_whirl("campbell --no-such-option x.toml");
  EXPECT_EQ(run.exit_code, 2);
}

TEST(CliBadInput, DirectoryIsNotACaseFile) {
  const CliRun run = run_whirl("check " + std::string(WHIRL_SOURCE_DIR) + "/cases");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/cases: is a directory; expected a case file"), std::string::npos)
      << run.err;
}

// 65536 x 65536 overflowed the node count in int and crashed check, modes and campbell.
TEST(CliBadInput, HugeFilmGridIsRefused) {
  const std::string set = "--set bearings.0.film.grid=[65536,65536]";
  for (const std::string command : {"check", "modes --speed 100"}) {
    const CliRun run = run_whirl(command + " " + source_case("laval_circular.toml") + " " + set);
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_NE(run.err.find(set + ": bearings[0].film.grid = [65536, 65536]; expected at most"),
              std::string::npos)
        << run.err;
  }
}

TEST(CliBadInput, UnknownSpectrogramChannelIsRefusedBeforeTheRun) {
  const CliRun run = run_whirl("verify " + source_case("laval_circular.toml") +
                               " --set spectrogram.channel=nowhere.y");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("--set spectrogram.channel=nowhere.y: spectrogram.channel = "
                         "\"nowhere.y\"; expected"),
            std::string::npos)
      << run.err;
}

// Switching the profile from the command line ignores the file's ramp keys, with a note.
TEST(CliBadInput, ProfileSwitchedBySetNotesTheIgnoredKeys) {
  const std::string path = source_case("laval_circular.toml");
  const CliRun run = run_whirl("check " + path + " --set runup.profile=constant");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("whirl: note: " + path + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("runup.speed_end = "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("ignored (not used with profile = \"constant\", set by --set "
                         "runup.profile=constant)"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run_whirl("check " + path + " --set runup.profile=constant --quiet").err, "");
}

}  // namespace
}  // namespace whirl::test
