// The fault campaign of issue 16, CLI side: outputs that cannot be written, options out of
// range, missing tables, signals at the start, unknown words and concurrent screens. Each
// must end with exit 2 naming the option, key or path before the computation (or exit 3 for
// numerical trouble, 130 for a signal), and no CSV or JSON may hold NaN or inf.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/file.h>
#include <unistd.h>

#include <regex>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

namespace fs = std::filesystem;

std::string jeffcott() { return source_case("jeffcott_cross_coupled.toml"); }
std::string laval() { return source_case("laval_circular.toml"); }
std::string turbocharger() { return source_case("turbocharger_frb_6lobe.toml"); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("whirl_fault_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

// Runs a shell command line in a fresh directory, stdout and stderr captured as run_whirl does.
CliRun run_shell(const std::string& command) {
  const fs::path dir = fresh_dir("shell");
  fs::create_directories(dir);
  const int status = std::system(("cd " + dir.string() + " && " + command + " >stdout.txt 2>stderr.txt").c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_file(dir / "stdout.txt");
  run.err = read_file(dir / "stderr.txt");
  fs::remove_all(dir);
  return run;
}

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

// Expects exit 2 and every needle in stderr.
void expect_refused(const CliRun& run, const std::vector<std::string>& needles) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  for (const std::string& n : needles) EXPECT_TRUE(contains(run.err, n)) << "no '" << n << "' in\n" << run.err;
}

// A non-finite number as CSV or JSON text: inf, -inf, nan, NaN, infinity (not inside words).
bool has_non_finite(const std::string& text) {
  static const std::regex pattern(R"((^|[,\s:\[])-?(inf|nan|infinity)($|[,\s\]}]))", std::regex::icase);
  return std::regex_search(text, pattern);
}

TEST(CliFault, NonFiniteDetectorWorks) {
  EXPECT_TRUE(has_non_finite("1,2,inf,x\n"));
  EXPECT_TRUE(has_non_finite("1,-nan\n"));
  EXPECT_FALSE(has_non_finite("speed,info,nano\n1,,2\n"));
}

// F2: the log decrement of an overdamped mode is an empty field, not inf.
TEST(CliFault, CampbellOutputsHoldNoNonFiniteNumbers) {
  const fs::path out = fresh_dir("campbell_csv");
  const CliRun run = run_whirl("campbell " + laval() + " --speeds 50:400:8 --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = read_file(out / "campbell.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_FALSE(has_non_finite(csv)) << csv;
  EXPECT_TRUE(contains(csv, "log decrement [-] (empty: overdamped)")) << csv;
  EXPECT_TRUE(std::regex_search(csv, std::regex(",,(forward|backward|mixed|none),"))) << "no overdamped mode in\n" << csv;
  EXPECT_FALSE(has_non_finite(read_file(out / "campbell.json")));
  fs::remove_all(out);
}

// F3: --out that is a file, or under /proc.
TEST(CliFault, OutThatIsAFileIsRefusedBeforeComputing) {
  const fs::path file = fresh_dir("out_file");
  std::ofstream(file) << "x";
  expect_refused(run_whirl("campbell " + jeffcott() + " --out " + file.string()),
                 {"--out = '" + file.string() + "'", "not a directory"});
  fs::remove(file);
}

TEST(CliFault, OutUnderProcIsRefused) {
  expect_refused(run_whirl("modes " + jeffcott() + " --speed 100 --out /proc/whirl_x"),
                 {"--out = '/proc/whirl_x'", "cannot create"});
}

TEST(CliFault, UnwritableOutDirectoryIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a read-only directory";
  const fs::path dir = fresh_dir("read_only");
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  expect_refused(run_whirl("campbell " + jeffcott() + " --out " + dir.string()),
                 {"--out = '" + dir.string() + "'", "cannot create files"});
  fs::permissions(dir, fs::perms::owner_all);
  fs::remove_all(dir);
}

// Runs `whirl COMMAND --out D` with D/file a directory: exit 2 naming it, and no summary
// (COMMAND.json) written, i.e. refused before the computation.
void expect_artifact_directory_refused(const std::string& command, const std::string& args,
                                       const std::string& file) {
  const fs::path out = fresh_dir(command + "_" + file);
  fs::create_directories(out / file);
  expect_refused(run_whirl(command + " " + args + " --out " + out.string()),
                 {"--out = '" + out.string() + "'", (out / file).string() + " is a directory"});
  EXPECT_FALSE(fs::exists(out / (command + ".json")));
  fs::remove_all(out);
}

// F6: a directory where campbell.csv goes was silently skipped (exit 0).
TEST(CliFault, ArtifactThatIsADirectoryIsRefused) {
  expect_artifact_directory_refused("campbell", jeffcott(), "campbell.csv");
}

// F3: runup.csv and screen_designs.jsonl that cannot be written: refused before the run.
TEST(CliFault, UnwritableRunupSeriesAndScreenJournalAreRefused) {
  expect_artifact_directory_refused("runup", laval(), "runup.csv");
  expect_artifact_directory_refused("screen", jeffcott() + " --sweep rotor.nodes.0.mass=5,10",
                                    "screen_designs.jsonl");
}

// F5: a count that cannot fit. The bound (kMaxListLength) is the case file's too.
TEST(CliFault, HugeSpeedCountIsRefused) {
  expect_refused(run_whirl("campbell " + jeffcott() + " --speeds 50:2000:1000000000"), {"--speeds", "COUNT"});
  expect_refused(run_whirl("campbell " + jeffcott() + " --speeds 50:2000:1e30"), {"--speeds", "COUNT"});
  expect_refused(run_whirl("campbell " + jeffcott() + " --speeds 50:2000:100001"),
                 {"--speeds = '50:2000:100001'", "a COUNT from 1 to 100000"});
  expect_refused(run_whirl("check " + jeffcott() + " --set 'campbell.speeds={from=50,to=2000,count=100001}'"),
                 {"--set campbell.speeds=", "campbell.speeds.count = 100001; expected an integer <= 100000"});
}

// The bound itself runs: 100000 speeds of the Jeffcott rotor take ~2 s and ~0.2 GB.
TEST(CliFault, SpeedCountAtTheBoundRuns) {
  const CliRun run = run_whirl("campbell " + jeffcott() + " --quiet --json --speeds 50:2000:100000");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  ASSERT_EQ(summary.at("speeds_hz").size(), 100000u);
  EXPECT_EQ(summary.at("speeds_hz").back().get<double>(), 2000.0);
  EXPECT_TRUE(summary.at("failures").empty()) << summary.at("failures");
}

// F10: speeds must be finite, > 0 and increasing, as [campbell].speeds in a case file.
TEST(CliFault, CampbellSpeedsOutOfRangeAreRefused) {
  expect_refused(run_whirl("campbell " + jeffcott() + " --speeds=-100,100"), {"--speeds = '-100,100'", "> 0"});
  expect_refused(run_whirl("campbell " + laval() + " --speeds 0:400:5"), {"--speeds = '0:400:5'", "> 0"});
  expect_refused(run_whirl("campbell " + laval() + " --speeds 100,inf"), {"--speeds = '100,inf'", "finite"});
  expect_refused(run_whirl("campbell " + jeffcott() + " --speeds 200,100"), {"--speeds", "increasing"});
}

// F9: a non-finite speed, and a mass whose weight overflows.
TEST(CliFault, NonFiniteSpeedIsRefused) {
  expect_refused(run_whirl("modes " + laval() + " --speed nan"), {"--speed", "finite"});
  expect_refused(run_whirl("modes " + laval() + " --speed 0"), {"--speed", "> 0"});
}

TEST(CliFault, MassWhoseWeightOverflowsIsNamed) {
  expect_refused(run_whirl("modes " + laval() + " --speed 400 --set rotor.nodes.1.mass=1e308"),
                 {laval(), "rotor node 'disk'", "mass = 1e+308 kg"});
}

// F4: a clearance whose film thickness underflows (h^3 = 0) ended in exit 4 ("KLU singular
// matrix"). The reader bounds every film's clearance by its radius: exit 2 at the --set.
TEST(CliFault, VanishingClearanceIsRefusedAtTheOverride) {
  const CliRun run = run_whirl("modes " + turbocharger() + " --speed 400 --set bearings.0.outer.clearance=1e-200");
  expect_refused(run, {"--set bearings.0.outer.clearance=1e-200", "bearings[0].outer.clearance = 1e-200 m",
                       "between 1e-5 R and R (R = 0.0065 m)"});
  EXPECT_FALSE(contains(run.err, "KLU")) << run.err;
}

// F8: verify without [runup] names the table and the file before the Campbell sweep.
TEST(CliFault, VerifyWithoutRunupNamesTheTable) {
  const CliRun run = run_whirl("verify " + jeffcott());
  expect_refused(run, {jeffcott(), "missing table [runup]"});
  EXPECT_FALSE(contains(run.err, "linear analysis")) << run.err;
}

TEST(CliFault, CampbellWithoutSpeedsNamesTheKey) {
  const std::string text = std::regex_replace(read_file(jeffcott()), std::regex("speeds = \\{[^}]*\\}\n"), "");
  const std::string path = write_case("no_speeds", text);
  expect_refused(run_whirl("campbell " + path), {path, "[campbell].speeds", "--speeds"});
  expect_refused(run_whirl("screen " + path + " --sweep rotor.nodes.0.mass=5,10"), {path, "[campbell].speeds"});
  fs::remove(path);
}

// F11: --orbits is read before the run-up, whose runup.json was never written.
TEST(CliFault, BadOrbitsAreRefusedBeforeTheRunup) {
  const fs::path out = fresh_dir("orbits");
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = run_whirl("runup " + laval() + " --orbits x,y --out " + out.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expect_refused(run, {"--orbits = 'x,y'"});
  EXPECT_FALSE(fs::exists(out / "runup.csv"));
  EXPECT_LT(seconds, 10.0) << "the run-up ran first";
  expect_refused(run_whirl("runup " + laval() + " --orbits=-5,100"), {"--orbits", "> 0"});
  fs::remove_all(out);
}

// F15: the unknown word is named.
TEST(CliFault, UnknownCommandAndOptionAreNamed) {
  expect_refused(run_whirl("frobnicate"), {"unknown command 'frobnicate'", "campbell"});
  expect_refused(run_whirl("--bogus"), {"unknown option '--bogus'"});
  EXPECT_EQ(run_whirl("--version").exit_code, 0);
}

// Waits (up to 2 s) until process $p catches SIGTERM (bit 14 of SigCgt): a signal before main()
// has installed the handlers would kill it whatever whirl does (the dynamic loading of a
// loaded machine can take longer than a fixed sleep).
const std::string kAfterHandlers =
    "for i in $(seq 200); do m=$(grep SigCgt /proc/$p/status | cut -f2); "
    "[ -n \"$m\" ] && (( (16#$m >> 14) & 1 )) && break; sleep 0.01; done; ";

// F14: SIGTERM during the start (the 6-lobe turbocharger's start equilibrium, which ends
// after about 0.2 s in a Release build) ends the run like a later one: exit 130 and the
// summary written.
TEST(CliFault, EarlySigtermKeepsWhatExists) {
  const fs::path out = fresh_dir("sigterm");
  const fs::path rc = fresh_dir("sigterm_rc");
  const std::string script = std::string(WHIRL_EXE) + " runup " + turbocharger() + " --quiet --out " + out.string() +
                             " & p=$!; " + kAfterHandlers + "kill -TERM $p; wait $p; echo $? > " + rc.string();
  ASSERT_EQ(std::system(("bash -c '" + script + "' >/dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(read_file(rc), "130\n");
  ASSERT_TRUE(fs::exists(out / "runup.json"));
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "runup.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  fs::remove_all(out);
  fs::remove(rc);
}

// Two screens into one --out: the second waits for the first's lock, and Ctrl-C ends the wait.
TEST(CliFault, ScreenWaitsForTheLockOfAnotherScreen) {
  const fs::path out = fresh_dir("lock");
  fs::create_directories(out);
  const int fd = ::open((out / "screen.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const std::string sweep = " --sweep rotor.nodes.0.mass=5,10,20 --out " + out.string();
  const CliRun waited = run_shell("bash -c '\"$0\" \"$@\" & p=$!; sleep 1; kill -INT $p; wait $p' " +
                                  std::string(WHIRL_EXE) + " screen " + jeffcott() + sweep);
  EXPECT_EQ(waited.exit_code, 130) << waited.err;
  EXPECT_TRUE(contains(waited.err, "another screen is writing into " + out.string())) << waited.err;
  EXPECT_FALSE(fs::exists(out / "screen_designs.jsonl"));
  ::close(fd);
  const CliRun free = run_whirl("screen " + jeffcott() + sweep + " --quiet --json");
  ASSERT_EQ(free.exit_code, 0) << free.err;
  EXPECT_EQ(nlohmann::json::parse(free.out)["computed"], 3);
  fs::remove_all(out);
}

TEST(CliFault, TwoConcurrentScreensComputeEachDesignOnce) {
  const fs::path out = fresh_dir("concurrent");
  const fs::path a = fresh_dir("concurrent_a.json"), b = fresh_dir("concurrent_b.json");
  const std::string screen = std::string(WHIRL_EXE) + " screen " + jeffcott() +
                             " --sweep rotor.nodes.0.mass=1:40:40 --quiet --json --out " + out.string();
  const std::string script = screen + " > " + a.string() + " & " + screen + " > " + b.string() + " & wait";
  ASSERT_EQ(std::system(("bash -c '" + script + "'").c_str()), 0);
  const nlohmann::json first = nlohmann::json::parse(read_file(a)), second = nlohmann::json::parse(read_file(b));
  EXPECT_EQ(first["computed"].get<int>() + second["computed"].get<int>(), 40);
  nlohmann::json designs_a = first["designs"], designs_b = second["designs"];
  for (auto* designs : {&designs_a, &designs_b})
    for (auto& d : *designs) d.erase("wall_time_s");
  EXPECT_EQ(designs_a, designs_b);
  fs::remove_all(out);
  fs::remove(a);
  fs::remove(b);
}

}  // namespace
}  // namespace whirl::test
