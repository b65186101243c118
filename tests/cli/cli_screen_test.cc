// whirl screen: the mechanics of screening (sweeps, linked keys, ranking, threads, MPI ranks,
// resume, failing designs, --film) on the Jeffcott rotor with cross-coupling, whose onset has a
// closed form, and the mapping of the profile options onto the case keys.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <numbers>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

// Jeffcott rotor m = 10 kg, k = 1e6 N/m, damping c, cross-coupling q = 10 N s/m per rad/s
// (cases/jeffcott_cross_coupled.toml): with r = y + i z the forward whirl obeys
// m r'' + c r' + k r - i q Omega r = 0, neutral (r = e^{i w t}) at w = omega_n = sqrt(k/m)
// and c omega_n = q Omega, so the onset is Omega = c omega_n / q (Childs 1993, Sec. 3.5).
constexpr double kMass = 10.0, kStiffness = 1e6, kCrossCoupling = 10.0;
double onset_hz(double damping) {
  return damping * std::sqrt(kStiffness / kMass) / kCrossCoupling / (2.0 * std::numbers::pi);
}
// The onset is refined by bisection to a relative bracket of 1e-8 (CampbellOptions) on a
// 2x2 dense eigenproblem (round-off ~1e-13): 1e-6 leaves room for both and nothing else.
constexpr double kOnsetTolerance = 1e-6;

// The same damping on both axes: linked keys.
const std::string kDamping = "bearings.0.damping.0.0,bearings.0.damping.1.1";

std::string jeffcott() { return source_case("jeffcott_cross_coupled.toml"); }

nlohmann::json summary_of(const CliRun& run) {
  EXPECT_FALSE(run.out.empty()) << run.err;
  return nlohmann::json::parse(run.out.empty() ? std::string("{}") : run.out);
}

// The designs without what legitimately differs between runs (the wall time).
nlohmann::json results_of(const nlohmann::json& summary) {
  nlohmann::json designs = summary.at("designs");
  for (auto& d : designs) d.erase("wall_time_s");
  return designs;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("whirl_screen_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(CliScreen, JeffcottDampingSweepReproducesClosedFormOnset) {
  const std::vector<double> damping = {50.0, 100.0, 150.0};
  const CliRun run = run_whirl("screen " + jeffcott() + " --sweep " + kDamping + "=50,100,150 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 3u);
  for (size_t i = 0; i < damping.size(); ++i) {
    const nlohmann::json& d = s["designs"][i];
    SCOPED_TRACE(d.dump());
    EXPECT_EQ(d["status"], "ok");
    EXPECT_DOUBLE_EQ(d["values"][kDamping].get<double>(), damping[i]);
    ASSERT_TRUE(d["onset_speed_hz"].is_number());
    EXPECT_NEAR(d["onset_speed_hz"].get<double>(), onset_hz(damping[i]), kOnsetTolerance * onset_hz(damping[i]));
    // The whirl at onset is the natural frequency omega_n / 2 pi = 50.33 Hz (same tolerance).
    EXPECT_NEAR(d["onset_frequency_hz"].get<double>(), std::sqrt(kStiffness / kMass) / (2 * std::numbers::pi),
                kOnsetTolerance * 50.33);
    EXPECT_FALSE(d["stable"].get<bool>());
    // Beyond the onset the forward mode has negative damping somewhere in the range.
    EXPECT_LT(d["min_damping_ratio"].get<double>(), 0.0);
    const std::vector<std::string> overrides = d["overrides"];
    EXPECT_NE(std::find(overrides.begin(), overrides.end(),
                        "bearings.0.damping.1.1=" + std::to_string(static_cast<int>(damping[i]))),
              overrides.end());
  }
  // Ranking: all unstable, so the highest onset (largest damping) first.
  EXPECT_EQ(s["ranking"], nlohmann::json({2, 1, 0}));
  EXPECT_EQ(s["best"], 2);
  EXPECT_EQ(s["designs"][2]["rank"], 1);
  EXPECT_EQ(s["computed"], 3);
  EXPECT_EQ(s["skipped"], 0);
}

TEST(CliScreen, StableDesignsRankFirstByDampingMargin) {
  // c = 300 and 400 N s/m put the onset at 1510 and 2013 Hz, beyond the 1000 Hz range: stable
  // throughout, ranked above the unstable c = 100 and ordered by the larger margin.
  const CliRun run = run_whirl("screen " + jeffcott() + " --sweep " + kDamping + "=100,300,400 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = summary_of(run);
  EXPECT_TRUE(s["designs"][1]["stable"].get<bool>());
  EXPECT_TRUE(s["designs"][1]["onset_speed_hz"].is_null());
  EXPECT_TRUE(s["designs"][2]["stable"].get<bool>());
  EXPECT_GT(s["designs"][2]["min_damping_ratio"].get<double>(), s["designs"][1]["min_damping_ratio"].get<double>());
  EXPECT_EQ(s["ranking"], nlohmann::json({2, 1, 0}));
}

TEST(CliScreen, ThreadedResultsEqualSerial) {
  const std::string args = "screen " + jeffcott() + " --sweep " + kDamping + "=40:160:7 --sweep rotor.nodes.0.mass=8,10 --json --quiet";
  const CliRun serial = run_whirl(args);
  const CliRun threaded = run_whirl(args + " --threads 3");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(threaded.exit_code, 0) << threaded.err;
  const nlohmann::json a = summary_of(serial), b = summary_of(threaded);
  ASSERT_EQ(a["designs"].size(), 14u);
  EXPECT_EQ(results_of(a), results_of(b));
  EXPECT_EQ(a["ranking"], b["ranking"]);
}

TEST(CliScreen, ResumeSkipsExactlyTheFinishedDesigns) {
  const auto out = fresh_dir("resume");
  const std::string args = "screen " + jeffcott() + " --sweep " + kDamping + "=50:150:5 --json --quiet --out " + out.string();
  const CliRun first = run_whirl(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto journal = out / "screen_designs.jsonl";
  std::vector<std::string> lines;
  {
    std::ifstream in(journal);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 5u);
  const nlohmann::json removed = nlohmann::json::parse(lines[2]);
  {
    std::ofstream rewrite(journal);
    for (size_t i = 0; i < lines.size(); ++i)
      if (i != 2) rewrite << lines[i] << "\n";
    rewrite << lines[3].substr(0, lines[3].size() / 2);  // and a line cut by an interruption
  }
  const CliRun second = run_whirl(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json s = summary_of(second);
  EXPECT_EQ(s["computed"], 1);
  EXPECT_EQ(s["skipped"], 4);
  EXPECT_EQ(results_of(s), results_of(summary_of(first)));
  // The recomputed design is the removed one, appended after the cut line.
  std::vector<std::string> after;
  {
    std::ifstream in(journal);
    for (std::string line; std::getline(in, line);) after.push_back(line);
  }
  ASSERT_EQ(after.size(), 6u);
  EXPECT_EQ(nlohmann::json::parse(after.back())["overrides"], removed["overrides"]);
  EXPECT_TRUE(std::filesystem::exists(out / "screen.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "screen.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "screen_map.gp"));
  EXPECT_TRUE(std::filesystem::exists(out / "screen_damping.gp"));
  // A third run computes nothing.
  const nlohmann::json third = summary_of(run_whirl(args));
  EXPECT_EQ(third["computed"], 0);
  EXPECT_EQ(third["skipped"], 5);
  std::filesystem::remove_all(out);
}

TEST(CliScreen, InvalidDesignIsRecordedAndTheScreenGoesOn) {
  // A negative mass is rejected by the case reader for that design only.
  const CliRun run = run_whirl("screen " + jeffcott() + " --sweep rotor.nodes.0.mass=10,-1,12 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 3u);
  EXPECT_EQ(s["designs"][0]["status"], "ok");
  EXPECT_EQ(s["designs"][1]["status"], "invalid");
  EXPECT_NE(s["designs"][1]["message"].get<std::string>().find("--set rotor.nodes.0.mass=-1"), std::string::npos)
      << s["designs"][1]["message"];
  EXPECT_FALSE(s["designs"][1]["stable"].get<bool>());
  EXPECT_EQ(s["designs"][2]["status"], "ok");
  EXPECT_EQ(s["invalid"], 1);
  EXPECT_EQ(s["ranking"].back(), 1);  // invalid designs rank last
  // The onset moves with omega_n = sqrt(k/m): c omega_n / q for m = 12.
  const double expected = 100.0 * std::sqrt(kStiffness / 12.0) / kCrossCoupling / (2 * std::numbers::pi);
  EXPECT_NEAR(s["designs"][2]["onset_speed_hz"].get<double>(), expected, kOnsetTolerance * expected);
}

// The Laval case with short-bearing films (Gumbel cavitation, as the short model requires):
// cheap designs with real films.
const std::string kShortFilms =
    " --set bearings.0.film.model=short --set bearings.1.film.model=short"
    " --set bearings.0.film.cavitation=gumbel --set bearings.1.film.cavitation=gumbel";

TEST(CliScreen, NumericallyFailingDesignIsRecordedAndTheScreenGoesOn) {
  // 1e9 m/s^2 of gravity on the 2.5 kg disk (1.25e9 N per bearing) is far beyond what the
  // films can carry: no equilibrium (or a closed film) for that design only.
  const CliRun run = run_whirl("screen " + source_case("laval_circular.toml") + kShortFilms +
                               " --set 'campbell.speeds=[100,400]' --sweep 'rotor.gravity=[0,-9.81],[0,-1e9],[0,-5]' "
                               "--json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 3u);
  EXPECT_EQ(s["designs"][0]["status"], "ok") << s["designs"][0]["message"];
  EXPECT_EQ(s["designs"][1]["status"], "failed");
  EXPECT_NE(s["designs"][1]["message"].get<std::string>().find("100 Hz"), std::string::npos) << s["designs"][1]["message"];
  EXPECT_FALSE(s["designs"][1]["stable"].get<bool>());
  EXPECT_EQ(s["designs"][2]["status"], "ok") << s["designs"][2]["message"];
  EXPECT_EQ(s["failed"], 1);
  EXPECT_EQ(s["ranking"].back(), 1);
}

TEST(CliScreen, ProfileOptionsSetTheChosenFilmKeys) {
  // Only the key mapping and the reader's verdict are checked here (amplitude 1.2 is not a
  // profile: expected < 1); the margins of lobed films are the subject of the stability tests.
  const CliRun run = run_whirl("screen " + source_case("laval_circular.toml") +
                               " --film left --lobes 3 --amplitudes 0.1,1.2 --phases 30" + kShortFilms + " --set 'campbell.speeds=[100]' --json --quiet");
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 2u) << run.err;
  const std::vector<std::string> overrides = s["designs"][0]["overrides"];
  for (const char* o : {"bearings.0.film.profile.lobes=3", "bearings.0.film.profile.amplitude=0.1",
                        "bearings.0.film.profile.phase_deg=30"})
    EXPECT_NE(std::find(overrides.begin(), overrides.end(), o), overrides.end()) << o;
  for (const std::string& o : overrides) EXPECT_EQ(o.find("bearings.1.film.profile"), std::string::npos) << o;
  EXPECT_NE(s["designs"][0]["status"], "invalid") << s["designs"][0]["message"];
  EXPECT_EQ(s["designs"][1]["status"], "invalid");
  EXPECT_NE(s["designs"][1]["message"].get<std::string>().find("bearings.0.film.profile.amplitude"), std::string::npos);
  EXPECT_EQ(s["designs"][0]["values"]["lobes"], 3);
  EXPECT_EQ(s["designs"][1]["values"]["amplitude"], 1.2);
}

TEST(CliScreen, ZeroAmplitudeIsTheCircularBearing) {
  // c(phi) = c_nom (1 + amplitude cos(lobes (phi - phase))) (docs/design.md §3): at amplitude 0
  // the lobe count cannot matter and the design is the plain case, as `whirl campbell` sees it.
  const std::string speeds = " --set 'campbell.speeds={from=100,to=900,count=5}'";
  const CliRun run = run_whirl("screen " + source_case("laval_circular.toml") + kShortFilms + speeds +
                               " --lobes 2,3 --amplitudes 0,0.2 --json --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 4u);
  const nlohmann::json &two = s["designs"][0], &three = s["designs"][2];
  ASSERT_EQ(two["status"], "ok") << two["message"];
  EXPECT_EQ(two["onset_speed_hz"], three["onset_speed_hz"]);
  EXPECT_EQ(two["min_damping_ratio"], three["min_damping_ratio"]);
  const CliRun plain = run_whirl("campbell " + source_case("laval_circular.toml") + kShortFilms + speeds + " --json --quiet");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const nlohmann::json c = summary_of(plain);
  // The least damping ratio over modes and speeds, and the first speed where a mode is
  // unstable (the crossing if one was tracked, else the first speed with a negative ratio).
  double least = 1e300;
  nlohmann::json first_unstable = nullptr;
  for (size_t k = 0; k < c["speeds_hz"].size(); ++k)
    for (const auto& m : c["modes"])
      if (m["damping_ratio"][k].is_number()) {
        least = std::min(least, m["damping_ratio"][k].get<double>());
        if (m["damping_ratio"][k].get<double>() < 0 && first_unstable.is_null()) first_unstable = c["speeds_hz"][k];
      }
  EXPECT_EQ(two["min_damping_ratio"].get<double>(), least);
  EXPECT_EQ(two["onset_speed_hz"], c["onset"].is_null() ? first_unstable : c["onset"]["speed_hz"]);
  for (const auto& d : s["designs"]) {
    if (d["stable"].get<bool>()) {
      EXPECT_GE(d["min_damping_ratio"].get<double>(), 0.0) << d.dump();
    }
  }
  // The baseline of the summary is the amplitude-0 design of the best design's lobe count.
  ASSERT_TRUE(s["baseline"].is_object());
  EXPECT_EQ(s["baseline"]["values"]["amplitude"], 0);
  EXPECT_EQ(s["baseline"]["values"]["lobes"], s["designs"][s["best"].get<int>()]["values"]["lobes"]);
}

TEST(CliScreen, FloatingRingProfilesSitOnTheRing) {
  // One speed keeps the design cheap; the overrides are what is checked (the ring carries the
  // profile: bore on the inner film, journal on the outer).
  const std::string args = "screen " + source_case("turbocharger_frb_6lobe.toml") + " --film turbine_ring";
  const CliRun run = run_whirl(args + " --lobes 3 --set 'campbell.speeds=[1000]' --json --quiet");
  const nlohmann::json s = summary_of(run);
  ASSERT_EQ(s["designs"].size(), 1u) << run.err;
  const std::vector<std::string> overrides = s["designs"][0]["overrides"];
  for (const char* o : {"bearings.0.inner.profile.surface=\"bore\"", "bearings.0.outer.profile.surface=\"journal\"",
                        "bearings.0.inner.profile.lobes=3", "bearings.0.outer.profile.lobes=3"})
    EXPECT_NE(std::find(overrides.begin(), overrides.end(), o), overrides.end()) << o;
  for (const std::string& o : overrides) EXPECT_EQ(o.find("bearings.1."), std::string::npos) << o;
  EXPECT_EQ(s["designs"][0]["status"], "ok") << s["designs"][0]["message"];
  // A value that makes the only design invalid is refused before any analysis, naming both films' keys.
  const CliRun invalid = run_whirl(args + " --lobes 0 --json --quiet");
  EXPECT_EQ(invalid.exit_code, 2) << invalid.err;
  for (const char* key : {"--set bearings.0.inner.profile.lobes=0", "--set bearings.0.outer.profile.lobes=0"})
    EXPECT_NE(invalid.err.find(key), std::string::npos) << invalid.err;
}

TEST(CliScreen, BadOptionsAreInputErrors) {
  const auto expect_bad = [](const std::string& args, const std::string& needle) {
    const CliRun run = run_whirl("screen " + args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(needle), std::string::npos) << run.err;
  };
  expect_bad(jeffcott(), "nothing to screen");
  expect_bad(jeffcott() + " --sweep bearings.0.damping.0.0", "--sweep = 'bearings.0.damping.0.0'");
  expect_bad(jeffcott() + " --sweep a=1,2 --sweep a=3", "swept by both");
  expect_bad(jeffcott() + " --lobes 2,3", "--film = 'all'");  // the Jeffcott case has no film
  expect_bad(source_case("laval_circular.toml") + " --film middle --lobes 2", "expected all, left, right");
  expect_bad(source_case("laval_circular.toml") + " --lobes 2:3", "--lobes = '2:3'");
}

bool mpi_build() { return run_whirl("--version").out.find("mpi") != std::string::npos; }

TEST(CliScreen, MpiRanksGiveTheSerialResults) {
  if (!mpi_build()) GTEST_SKIP() << "whirl built without MPI (WHIRL_WITH_MPI=OFF)";
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const std::string args = " screen " + jeffcott() + " --sweep " + kDamping + "=40:160:7 --json --quiet";
  const CliRun serial = run_whirl(args);
  const CliRun mpi = run_command("mpirun --allow-run-as-root --oversubscribe -np 2 " + std::string(WHIRL_EXE) + args);
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  const nlohmann::json a = summary_of(serial), b = summary_of(mpi);
  EXPECT_EQ(b["processes"], 2);
  EXPECT_EQ(results_of(a), results_of(b));
  EXPECT_EQ(a["ranking"], b["ranking"]);
}

TEST(CliScreen, MpiLaunchWithoutMpiBuildIsRefused) {
  if (mpi_build()) GTEST_SKIP() << "whirl built with MPI";
  // What mpirun sets for each of its ranks (Open MPI).
  const CliRun run = run_command("OMPI_COMM_WORLD_SIZE=2 " + std::string(WHIRL_EXE) + " screen " + jeffcott() +
                                 " --sweep " + kDamping + "=50,100");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("built without MPI"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace whirl::test
