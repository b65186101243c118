// Input the reader or a command must refuse before the long work (exit 2, naming the file:line:col
// or the option, the key and the value): a sample rate that aliases the run's speeds, a recording
// too large for the memory, film models without the chosen cavitation, profile or supply zones,
// output files that cannot be written, orbits outside the run; and --quiet, which silences
// progress only: a failing run's message and the stdout summary stay (the CLI probe of 2026-12-25).
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

namespace fs = std::filesystem;

// Rigid rotor in short films, run up from 150 to 260 Hz at 2000 samples/s.
std::string rigid() { return source_case("rigid_rotor_short_bearing.toml"); }

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

void expect_refused(const CliRun& run, const std::vector<std::string>& needles) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  for (const std::string& n : needles) EXPECT_TRUE(contains(run.err, n)) << "no '" << n << "' in\n" << run.err;
}

// Probe item 4: 150 samples/s alias a 93 Hz whirl to 56.5 Hz; 2 x 260 Hz is the least rate.
TEST(CliInputLimits, SampleRateBelowTwiceTheTopSpeedIsRefused) {
  expect_refused(run_whirl("check " + rigid() + " --set runup.sample_rate=519"),
                 {"--set runup.sample_rate=519: runup.sample_rate = 519 Hz; expected >= 2 x the run's highest "
                  "shaft speed (260 Hz), 520 Hz"});
  EXPECT_EQ(run_whirl("check " + rigid() + " --set runup.sample_rate=520").exit_code, 0);
  // A run cut short by its duration is judged by the speed it reaches: 200 Hz at 1 s of the
  // 50 Hz/s ramp.
  const std::string short_run = " --set runup.ramp_end=2.2 --set runup.duration=1.0 --set runup.sample_rate=";
  EXPECT_EQ(run_whirl("check " + rigid() + short_run + "400").exit_code, 0);
  expect_refused(run_whirl("check " + rigid() + short_run + "399"), {"(200 Hz), 400 Hz"});
  // The default rate (20 kHz) is named as such when the run is faster than 10 kHz.
  const std::string path = source_case("jeffcott_cross_coupled.toml");
  expect_refused(run_whirl("check " + path +
                           " --set runup.profile=constant --set runup.speed_start=12000 --set runup.duration=0.1"),
                 {"runup.sample_rate = 20000 Hz (the default); expected >= 2 x", "(12000 Hz)"});
}

// Probe item 7: 1e9 samples/s for 0.5 s grew to 1 GB in a minute; refused up front.
TEST(CliInputLimits, RecordingBeyondTheMemoryBoundIsRefused) {
  expect_refused(run_whirl("runup " + rigid() + " --set runup.sample_rate=1e9 --set runup.duration=0.5"),
                 {"--set runup.sample_rate=1e9: runup.sample_rate = 1000000000 Hz x runup.duration = 0.5 s records "
                  "5e+08 samples of 7 channels", "expected at most 1 GiB"});
  // Fewer channels fit more samples: 2.1e7 samples of time, speed and one channel (0.47 GiB).
  EXPECT_EQ(run_whirl("check " + rigid() +
                      " --set runup.sample_rate=1e7 --set runup.duration=2.1 --set 'runup.record=[\"journal.y\"]'")
                .exit_code,
            0);
}

// Probe item 9: the closed-form films' limits, at the conflicting key, with where the model is set.
TEST(CliInputLimits, FilmModelLimitsNameTheKeyAndWhereTheModelIsSet) {
  expect_refused(run_whirl("check " + rigid() + " --set bearings.0.film.cavitation=smooth"),
                 {"--set bearings.0.film.cavitation=smooth: bearings[0].film.cavitation = \"smooth\"; expected "
                  "\"gumbel\" or \"reynolds\" with model = \"short\" (set at " + rigid() + ":39:"});
  expect_refused(run_whirl("check " + rigid() + " --set bearings.0.film.model=long --set bearings.0.film.cavitation=reynolds"),
                 {"bearings[0].film.cavitation = \"reynolds\"; expected \"gumbel\" with model = \"long\" (set at "
                  "--set bearings.0.film.model=long)"});
  expect_refused(run_whirl("check " + rigid() + " --set bearings.0.film.model=long --set bearings.0.film.profile.lobes=3 "
                           "--set bearings.0.film.profile.amplitude=0.2"),
                 {"bearings[0].film.profile: a clearance profile needs model = \"reynolds\" or \"short\""});
  const CliRun supply = run_whirl("check " + rigid() + " --set 'bearings.0.film.supply=[{phi_deg=[80,100],pressure=2e5}]'");
  expect_refused(supply, {"bearings[0].film.supply: supply zones need model = \"reynolds\"; model = \"short\""});
  EXPECT_FALSE(contains(supply.err, "film: film:")) << supply.err;
}

// Probe item 13: a short film ignores the ambient pressure in its loads; said in a note.
TEST(CliInputLimits, AmbientPressureOfAClosedFormFilmIsNoted) {
  const CliRun run = run_whirl("check " + rigid() + " --set bearings.0.film.ambient_pressure=1e5");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "whirl: note: --set bearings.0.film.ambient_pressure=1e5: "
                                "bearings[0].film.ambient_pressure = 100000 Pa; with model = \"short\""))
      << run.err;
}

// Probe item 9: the reader's range of rtol is the integrator's, (0, 1), with the --set argument.
TEST(CliInputLimits, RelativeToleranceOfOneIsRefusedWithItsArgument) {
  expect_refused(run_whirl("check " + rigid() + " --set runup.rtol=1"),
                 {"--set runup.rtol=1: runup.rtol = 1; expected in (0, 1)"});
}

// Cosmetic: inf is refused as not finite, not as "not > 0".
TEST(CliInputLimits, InfiniteViscositySaysFinite) {
  expect_refused(run_whirl("check " + rigid() + " --set bearings.0.film.viscosity=inf"),
                 {"bearings[0].film.viscosity = inf Pa s; expected finite, > 0"});
}

// Probe item 13: --film on a journal bearing, --orbits outside the run's speeds.
TEST(CliInputLimits, FilmOfAJournalBearingAndOrbitsOutsideTheRunAreRefused) {
  expect_refused(run_whirl("bearing " + rigid() + " --film inner --speeds 100 --load 50"),
                 {"--film = 'inner'; bearing 'bearing' is a journal bearing"});
  expect_refused(run_whirl("runup " + rigid() + " --orbits 100,200"),
                 {"--orbits = '100,200'; expected speeds within the run's range 150 to 260 Hz", "found 100 Hz"});
}

// Probe item 6: --junit into a missing directory or onto a directory, before the analysis.
TEST(CliInputLimits, UnwritableJunitFileIsRefusedBeforeTheAnalysis) {
  expect_refused(run_whirl("verify " + rigid() + " --junit /nonexistent_whirl_dir/x.xml"),
                 {"--junit = '/nonexistent_whirl_dir/x.xml'; expected a file whirl can write: its directory "
                  "/nonexistent_whirl_dir does not exist"});
  const fs::path dir = fs::temp_directory_path() / ("whirl_junit_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  expect_refused(run_whirl("verify " + rigid() + " --junit " + dir.string()), {"it is a directory"});
  fs::remove_all(dir);
}

// Probe item 12: two cases of one stem would share --out DIR/<stem>.
TEST(CliInputLimits, VerifyCasesOfTheSameStemWithOutAreRefused) {
  const fs::path dir = fs::temp_directory_path() / ("whirl_stems_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  fs::copy_file(rigid(), dir / "a" / "base.toml");
  fs::copy_file(rigid(), dir / "b" / "base.toml");
  const std::string a = (dir / "a" / "base.toml").string(), b = (dir / "b" / "base.toml").string();
  expect_refused(run_whirl("verify " + a + " " + b + " --out " + (dir / "vo").string()),
                 {a + " and " + b + " would both write " + (dir / "vo").string() + "/base"});
  EXPECT_FALSE(fs::exists(dir / "vo" / "base" / "verify.json"));
  fs::remove_all(dir);
}

// Probe item 8: a misspelt --sweep key or an amplitude out of range makes every design invalid.
TEST(CliInputLimits, ScreenWhoseEveryDesignIsInvalidIsRefused) {
  const std::string jeffcott = source_case("jeffcott_cross_coupled.toml");
  expect_refused(run_whirl("screen " + jeffcott + " --sweep rotor.nodes.0.mas=5,10"),
                 {"all 2 designs are invalid", "design #0", "--set rotor.nodes.0.mas=5",
                  "did you mean 'mass'?"});
  expect_refused(run_whirl("screen " + source_case("laval_circular.toml") + " --lobes 3 --amplitudes 1.0"),
                 {"all 1 designs are invalid", "amplitude = 1; expected in [0, 1)"});
}

// Probe item 10: --quiet silences progress, not why a run failed, nor the summary on stdout.
TEST(CliInputLimits, QuietKeepsTheFailureMessageAndTheSummary) {
  const CliRun bearing = run_whirl("bearing " + rigid() + " --quiet --speeds 1,100 --load 1e5");
  EXPECT_EQ(bearing.exit_code, 3) << bearing.err;
  EXPECT_TRUE(contains(bearing.err, "whirl: at 1 Hz: ")) << bearing.err;
  EXPECT_TRUE(contains(bearing.out, "speed[Hz]")) << bearing.out;
  const CliRun campbell = run_whirl("campbell " + source_case("jeffcott_cross_coupled.toml") + " --quiet --speeds 50:400:8");
  EXPECT_EQ(campbell.exit_code, 0) << campbell.err;
  EXPECT_TRUE(contains(campbell.out, "jeffcott-cross-coupled: no onset of instability")) << campbell.out;
  EXPECT_EQ(campbell.err, "");
}

// Cosmetic: the frequency of a real eigenvalue (Im lambda = -0) is written as 0, not -0.0.
TEST(CliInputLimits, JsonHoldsNoNegativeZero) {
  const CliRun run = run_whirl("campbell " + rigid() + " --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(std::regex_search(run.out, std::regex(R"(-0\.0([,\s\]]|$))"))) << run.out;
}

}  // namespace
}  // namespace whirl::test
