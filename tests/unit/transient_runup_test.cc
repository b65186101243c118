// Run-up integration (transient/runup.h) on a Laval rotor with massless journals in linear
// bearings: algebraic journal velocities (IDASetId + IDACalcIC), supports eliminated,
// statistics, an interrupted run that keeps a valid CSV, dense and KLU solvers agreeing,
// a film that closes mid-run, bad input.
#include "transient/runup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "film/film_model.h"
#include "support/laval_case.h"
#include "support/runup_options.h"

namespace whirl {
namespace {

// Laval rotor (paper App. A.1 masses and shaft stiffness) in isotropic linear bearings.
Model laval(const std::vector<std::string>& overrides = {}) {
  const std::string bearing = test::laval_linear_bearing(2e6 * Eigen::Matrix2d::Identity(),
                                                         800.0 * Eigen::Matrix2d::Identity());
  return build_model(test::laval_case({.name = "laval-linear",
                                       .left_bearing = bearing,
                                       .right_bearing = bearing,
                                       .runup = R"(profile = "cosine"
speed_start = 50
speed_end = 150
hold = 0.05
ramp_end = 0.25
duration = 0.3
sample_rate = 5000
)"},
                                      overrides));
}

// A bearing whose "film" closes once the shaft turns faster than closing_speed (rad/s):
// below, an isotropic spring-damper (2e6 N/m, 800 N s/m) on a clearance of 10 um; above,
// evaluate() throws FilmClosedError with the ratio 1 + (Omega - closing_speed) / closing_speed.
class ClosingBearing final : public Bearing {
 public:
  explicit ClosingBearing(double closing_speed) : Bearing("left"), closing_speed_(closing_speed) {}
  int num_positions() const override { return 2; }
  bool has_ring() const override { return false; }
  std::vector<double> clearances() const override { return {kClearance}; }
  std::unique_ptr<BearingWorkspace> make_workspace() const override {
    return std::make_unique<BearingWorkspace>();
  }
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace&) const override {
    if (in.shaft_speed > closing_speed_) {
      const double ratio = 1.0 + (in.shaft_speed - closing_speed_) / closing_speed_;
      throw FilmClosedError(fmt::format("bearing 'left': film closes (eccentricity ratio {})", ratio), ratio);
    }
    BearingOutput out;
    out.force.head(2) = -2e6 * in.position.head(2) - 800.0 * in.velocity.head(2);
    out.eccentricity_ratio[0] = in.position.head(2).norm() / kClearance;
    return out;
  }

 private:
  static constexpr double kClearance = 1e-5;  // m
  double closing_speed_;
};

// The same rotor in the paper's short films (support/laval_case.h), run up along the
// paper's cosine ramp (eq. A1) from Hz to Hz, holding until hold and ramping until ramp_end
// (s); extra: more [runup] keys.
struct CosineRunup {
  double from, to, hold, ramp_end, duration, sample_rate;
  std::string extra;
};
Model laval_in_films(const CosineRunup& r) {
  const std::string runup = fmt::format(
      "profile = \"cosine\"\nspeed_start = {}\nspeed_end = {}\nhold = {}\nramp_end = {}\n"
      "duration = {}\nsample_rate = {}\n{}",
      r.from, r.to, r.hold, r.ramp_end, r.duration, r.sample_rate, r.extra);
  return build_model(test::laval_case({.name = "laval-films", .runup = runup}));
}

// A channel of the DAE (a) against the ODE's with every massless DOF given mass (b) and
// 2 mass (c): the ODE differs from the DAE by the journals' inertia, to first order in the
// mass, so the DAE is the limit m -> 0 when the Richardson extrapolation 2 b - c to m = 0
// meets it far closer than b does. Returns max |2 b - c - a| and max |b - a| of a channel.
struct MasslessLimit {
  double extrapolated = 0.0, effect = 0.0;
};
MasslessLimit massless_limit(const Model& model, double mass, const std::string& channel = "journal_left.y") {
  RunupOptions o = test::quiet();
  const auto recorded = [&](double m) {
    o.massless_mass = m;
    const RunupResult r = run_runup(model, o);
    EXPECT_EQ(r.status, RunupStatus::kCompleted) << r.message;
    return r.recording.column(channel);
  };
  const auto a = recorded(0.0), b = recorded(mass), c = recorded(2.0 * mass);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.size(), c.size());
  MasslessLimit out;
  for (std::size_t i = 0; i < std::min({a.size(), b.size(), c.size()}); ++i) {
    out.extrapolated = std::max(out.extrapolated, std::abs(2.0 * b[i] - c[i] - a[i]));
    out.effect = std::max(out.effect, std::abs(b[i] - a[i]));
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Runup, CompletesWithStatisticsAndRecordsEveryChannel) {
  const Model model = laval();
  RunupOptions o = test::quiet();
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  EXPECT_NEAR(r.end_time, 0.3, 1e-12);
  EXPECT_EQ(r.recording.num_rows(), 1501u);  // 0.3 s at 5 kHz, both ends included
  for (const char* c : {"time", "speed", "disk.y", "disk.z", "journal_left.y", "journal_right.z",
                        "left.fy", "right.fz"})
    EXPECT_TRUE(r.recording.has(c)) << c;
  EXPECT_FALSE(r.recording.has("left.eps"));  // a linear bearing has no film
  const RunupStatistics& s = r.statistics;
  EXPECT_GT(s.steps, 100);
  EXPECT_GE(s.residual_evaluations, s.steps);
  EXPECT_GT(s.jacobian_evaluations, 0);
  EXPECT_GE(s.nonlinear_iterations, s.steps);
  EXPECT_EQ(s.unknowns, 12);  // 6 positions + 6 velocities
  EXPECT_FALSE(s.sparse);
  EXPECT_GE(s.massless_iterations, s.residual_evaluations);  // the journals' force balance
  // Speed channel follows the profile (eq. A1) in Hz.
  const auto speed = r.recording.column("speed");
  EXPECT_NEAR(speed.front(), 50.0, 1e-9);
  EXPECT_NEAR(speed[750], 100.0, 1e-9);  // t = 0.15 s: the middle of the ramp
  EXPECT_NEAR(speed.back(), 150.0, 1e-9);
  // Bearing force = -K q - C q' of the linear bearing, on the journal.
  const std::size_t row = 1000;
  const double y = r.recording.value(row, r.recording.index("journal_left.y"));
  const double fy = r.recording.value(row, r.recording.index("left.fy"));
  // -K y alone; the damping force C y' is at most 800 N s/m x |y'|: bounded via |y|.
  EXPECT_NEAR(fy, -2e6 * y, 800.0 * 2.0 * 3.14159 * 150.0 * 5.0 * std::abs(y) + 1e-9);
}

// A linear ramp restarts IDA at its kinks (0.05 s and 0.25 s), and IDAReInit resets IDA's
// counters: the statistics add up the segments. Steps are at most one sample spacing, so
// 0.3 s at 5 kHz take at least 1500 (the last segment alone: about 250).
TEST(Runup, StatisticsAddUpTheSegmentsBetweenRestarts) {
  const Model model = laval({"runup.profile=\"linear\""});
  const RunupResult r = run_runup(model, test::quiet());
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  EXPECT_GE(r.statistics.steps, 1500);
  EXPECT_GE(r.statistics.residual_evaluations, r.statistics.steps);
}

TEST(Runup, StaticSagMatchesTheSpringsInSeriesWithTheBearings) {
  // At rest (speed ~ 0, no unbalance force) the disk sags by m g (1/k_shaft + 1/(2 k_b)):
  // 2.5 x 9.81 x (1/6e6 + 1/4e6) = 1.0219e-5 m, the journals by m g / (2 k_b).
  const Model model = laval({"runup.speed_start=0.001", "runup.speed_end=0.001"});
  RunupOptions o = test::quiet();
  o.settle_time = 1.0;  // the slowest mode decays within ~0.05 s
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const double g = 9.81 * 2.5;
  // Tolerance: rtol 1e-6 plus the decayed transient, far below 1e-4 relative.
  EXPECT_NEAR(r.recording.column("disk.z").back(), -g * (1.0 / 6e6 + 1.0 / 4e6), 1e-4 * 1.0219e-5);
  EXPECT_NEAR(r.recording.column("journal_left.z").back(), -g / 4e6, 1e-4 * g / 4e6);
  EXPECT_NEAR(r.recording.column("disk.y").back(), 0.0, 1e-12);
}

TEST(Runup, InterruptedRunKeepsAValidCsvAndItsStatus) {
  const Model model = laval();
  const auto dir = std::filesystem::temp_directory_path() / "whirl_transient_runup_test";
  std::filesystem::create_directories(dir);
  std::atomic<bool> stop{false};
  RunupOptions o;
  o.output_dir = dir.string();
  o.stop = &stop;
  o.progress_interval = 0.01;
  o.progress = [&](const RunupProgress& p) {
    if (p.time >= 0.1) stop = true;  // as the CLI's SIGINT handler would
  };
  const RunupResult r = run_runup(model, o);
  EXPECT_EQ(r.status, RunupStatus::kInterrupted);
  EXPECT_NE(r.message.find("interrupted"), std::string::npos);
  EXPECT_NEAR(r.end_time, 0.1, 1e-9);
  ASSERT_EQ(r.files.size(), 1u);
  const auto lines = lines_of(r.files[0]);
  ASSERT_EQ(lines.size(), 1 + r.recording.num_rows());
  EXPECT_EQ(lines[0].rfind("time [s],speed [Hz],", 0), 0u) << lines[0];
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  for (const auto& l : lines) EXPECT_EQ(fields(l), fields(lines[0]));
  EXPECT_NEAR(std::stod(lines.back().substr(0, lines.back().find(','))), r.end_time, 1e-9);
  std::filesystem::remove_all(dir);
}

// A stop request during the settling from rest ends the run there (a turbocharger settles
// for tens of seconds of wall time), with nothing recorded.
TEST(Runup, StopDuringSettlingEndsTheRun) {
  const Model model = laval();
  std::atomic<bool> stop{false};
  RunupOptions o = test::quiet();
  o.settle_time = 1.0;
  o.stop = &stop;
  o.progress_interval = 0.01;
  double stopped_at = 0.0;
  o.progress = [&](const RunupProgress& p) {
    if (p.time > -0.9 && !stop) {
      stop = true;
      stopped_at = p.time;
    }
  };
  const RunupResult r = run_runup(model, o);
  EXPECT_EQ(r.status, RunupStatus::kInterrupted);
  EXPECT_NE(r.message.find("settling"), std::string::npos) << r.message;
  EXPECT_LT(stopped_at, -0.8);
  EXPECT_LT(r.end_time, -0.8);
  EXPECT_EQ(r.recording.num_rows(), 0u);
}

TEST(Runup, DenseAndKluSolversAgree) {
  const Model model = laval({"runup.rtol=1e-9", "runup.atol=1e-13"});
  RunupOptions o = test::quiet();
  o.linear_solver = LinearSolverKind::kDense;
  const RunupResult dense = run_runup(model, o);
  o.linear_solver = LinearSolverKind::kKlu;
  const RunupResult klu = run_runup(model, o);
  ASSERT_EQ(dense.status, RunupStatus::kCompleted) << dense.message;
  ASSERT_EQ(klu.status, RunupStatus::kCompleted) << klu.message;
  EXPECT_TRUE(klu.statistics.sparse);
  const auto a = dense.recording.column("disk.y"), b = klu.recording.column("disk.y");
  ASSERT_EQ(a.size(), b.size());
  // Same Jacobian, different LU: rounding differences change IDA's step sequence, so the
  // two solutions differ by the global error of either run, not by its local tolerance
  // (at the case's rtol 1e-6 / atol 1e-9 m it reached 1.7e-8 m on this 4.5e-7 m orbit in a
  // build without the step bound). At 1e-9 / 1e-13 m it is 8e-12 m (measured).
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-10);
}

TEST(Runup, MasslessMassGivesAnOdeWithTheSameSolution) {
  const Model model = laval({"runup.rtol=1e-9", "runup.atol=1e-13"});
  // 1e-5 kg on each journal DOF moves its 1e-5 m orbit by 1.0e-10 m. The tight tolerances
  // keep the integration errors (~1e-12 m) below the 1e-11 m asked.
  const MasslessLimit limit = massless_limit(model, 1e-5);
  EXPECT_LT(limit.extrapolated, 1e-11);
  EXPECT_GT(limit.effect, 5e-11);  // the mass is felt: the test above is not vacuous
  RunupOptions o = test::quiet();
  o.massless_mass = -1.0;
  EXPECT_THROW(run_runup(model, o), std::invalid_argument);
}

// With linear bearings the massless DOFs' force balance is linear in their velocities, so
// with an exact dg/dv_Z the first chord step lands on the solution: at most two Newton
// iterations per solve (a step and its acceptance). A damper between the two journals
// couples all four massless velocities (each bearing couples y and z of its journal), so the
// difference columns need four colours; perturbing coupled columns together gives a wrong
// dg/dv_Z and many more iterations (docs/numerics.md, "Massless force balance in the oil whip").
TEST(Runup, CoupledMasslessJournalsGetAnExactForceBalanceJacobian) {
  const Model model = laval({R"(rotor.springs=[{between = ["journal_left", "disk"], stiffness = 3e6},
                                {between = ["disk", "journal_right"], stiffness = 3e6},
                                {between = ["journal_left", "journal_right"], stiffness = 0.0, damping = 600.0}])"});
  RunupOptions o = test::quiet();
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const RunupStatistics& st = r.statistics;
  // Solves: one per residual and per Jacobian evaluation, and IDACalcIC's few.
  const long solves = st.residual_evaluations + st.jacobian_evaluations;
  EXPECT_LE(st.massless_iterations, 2 * solves + 50) << solves;
}

// The Laval rotor in the paper's short films, through the onset into the oil whip (the
// cosine run-up of cases/laval_circular.toml to 6 s): the journals whirl at eps up to
// 0.99, where the film's damping is strongly anisotropic and turns with the eccentricity.
// The force balance's carried slope, turned with each journal, and its start, extrapolated
// in the journals' frames, keep it to about 1.5 film evaluations per residual; an unturned
// slope or an unextrapolated start fails the bounds (docs/numerics.md, "Massless force
// balance in the oil whip").
TEST(Runup, MasslessJournalsInOilWhipNeedAFewFilmEvaluationsPerResidual) {
  const Model model = laval_in_films({100.0, 2100.0, 2.0, 12.0, 6.0, 10000.0, ""});
  RunupOptions o = test::quiet();
  o.record = false;
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const RunupStatistics& st = r.statistics;
  // Each residual and each Jacobian evaluation of IDA solves the balance once.
  const double calls = static_cast<double>(st.residual_evaluations + st.jacobian_evaluations);
  EXPECT_LT(st.massless_jacobians, 0.03 * st.massless_balances) << st.massless_balances;
  EXPECT_LT(st.massless_balances, 1.6 * calls) << calls;
}

// The same limit in short films below the onset, where the force balance is nonlinear and
// solved iteratively, so the DAE's journals are only as good as the balance's solutions.
// 1e-4 kg is the lightest journal IDA's consistent start handles on the stiff journal-film
// mode; the tight tolerances keep the integration's own errors far below the mass's effect.
TEST(Runup, MasslessFilmJournalsAreTheLimitOfLightJournals) {
  const Model model = laval_in_films({50.0, 150.0, 0.05, 0.25, 0.3, 5000.0, "rtol = 1e-10\natol = 1e-14\n"});
  const MasslessLimit limit = massless_limit(model, 1e-4);
  EXPECT_LT(limit.extrapolated, 1e-2 * limit.effect);
  EXPECT_GT(limit.effect, 1e-10);  // the mass is felt: the test above is not vacuous
}

// The recorder takes a massless journal's film force from its force balance, here the
// spring's pull k (q_journal - q_disk), with no film solve at the samples (a film
// evaluated at IDA's interpolated journal velocity, the nested solve's 0.1 of IDA's
// tolerance times the film's damping, was 1e-3 N off); a journal with mass has its
// film evaluated at the sample. The light journals' film forces, extrapolated to m = 0,
// meet the balance's (1.3e-6 N of the mass's 4.2e-4 N).
TEST(Runup, RecordedFilmForceOfMasslessJournalsIsTheirForceBalance) {
  const Model model = laval_in_films({50.0, 150.0, 0.05, 0.25, 0.3, 5000.0, ""});
  const RunupResult r = run_runup(model, test::quiet());
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const Recording& rec = r.recording;
  struct Pull {
    const char *force, *journal, *disk;
  };
  for (const Pull& p : {Pull{"left.fy", "journal_left.y", "disk.y"}, Pull{"left.fz", "journal_left.z", "disk.z"},
                        Pull{"right.fy", "journal_right.y", "disk.y"}, Pull{"right.fz", "journal_right.z", "disk.z"}}) {
    const int force = rec.index(p.force), journal = rec.index(p.journal), disk = rec.index(p.disk);
    for (std::size_t i = 0; i < rec.num_rows(); i += 50) {
      const double pull = 3e6 * (rec.value(i, journal) - rec.value(i, disk));
      ASSERT_NEAR(rec.value(i, force), pull, 1e-9) << p.force << " at row " << i;
    }
  }
}

TEST(Runup, RecordedFilmForceOfMasslessJournalsIsTheLimitOfLightJournals) {
  const Model model = laval_in_films({50.0, 150.0, 0.05, 0.25, 0.3, 5000.0, "rtol = 1e-10\natol = 1e-14\n"});
  const MasslessLimit limit = massless_limit(model, 1e-4, "left.fy");
  EXPECT_LT(limit.extrapolated, 1e-2 * limit.effect);
  EXPECT_GT(limit.effect, 1e-6);  // N: the mass is felt
}

TEST(Runup, SupportedNodeStaysFixed) {
  const Model model = laval({"rotor.supports=[{at = \"journal_left\"}]"});
  RunupOptions o = test::quiet();
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  EXPECT_EQ(r.statistics.unknowns, 8);
  for (double y : r.recording.column("journal_left.z")) EXPECT_EQ(y, 0.0);
  EXPECT_LT(r.recording.column("disk.z").back(), 0.0);
}

TEST(Runup, SettleAtSpeedReturnsTheFinalState) {
  const Model model = laval();
  RunupOptions o = test::quiet();
  const RunupResult r = settle_at_speed(model, 80.0, 0.2, o);
  ASSERT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  EXPECT_EQ(r.recording.num_rows(), 0u);
  EXPECT_NEAR(r.final_state.shaft_speed, 2.0 * 3.141592653589793 * 80.0, 1e-9);
  EXPECT_LT(r.final_state.q(model.rotor.nodes[1].first_dof + 1), 0.0);  // sagging disk
}

TEST(Runup, FilmThatClosesEndsTheRunNamingWhereAfterRecordingWhatWasReached) {
  Model model = laval();
  const double closing_hz = 120.0;
  model.bearings[0].bearing = std::make_unique<ClosingBearing>(2.0 * std::numbers::pi * closing_hz);
  // The cosine ramp (paper eq. A1) 50 -> 150 Hz over [0.05, 0.25] s passes 120 Hz where
  // (1 - cos x) / 2 = 0.7, x = pi (t - 0.05) / 0.2.
  const double t_close = 0.05 + 0.2 * std::acos(-0.4) / std::numbers::pi;  // 0.176198 s
  const auto dir = std::filesystem::temp_directory_path() / "whirl_transient_runup_closing";
  std::filesystem::create_directories(dir);
  RunupOptions o = test::quiet();
  o.output_dir = dir.string();
  const RunupResult r = run_runup(model, o);
  ASSERT_EQ(r.status, RunupStatus::kFilmClosed) << r.message;
  ASSERT_TRUE(r.film_closed.has_value());
  const FilmClosure& fc = *r.film_closed;
  // The closure is seen by a trial step past t_close, at most one step (<= the sample
  // spacing 2e-4 s, IDASetMaxStep) beyond it, where the ramp adds at most
  // 50 pi / 0.2 x 2e-4 = 0.16 Hz.
  EXPECT_GE(fc.time, t_close);
  EXPECT_LE(fc.time, t_close + 2e-4);
  EXPECT_GE(fc.speed_hz, closing_hz);
  EXPECT_LE(fc.speed_hz, closing_hz + 0.16);
  EXPECT_EQ(fc.bearing, "left");
  // The ratio the bearing reported, at the speed of the closing trial.
  EXPECT_NEAR(fc.eccentricity_ratio, fc.speed_hz / closing_hz, 1e-9);
  for (const char* part : {"film closed at t = ", "bearing 'left'", "eccentricity ratio"})
    EXPECT_NE(r.message.find(part), std::string::npos) << r.message;
  // Everything up to the last sample before the closure is recorded and in the CSV: the
  // samples at k / 5000 s for k = 0 .. floor(5000 t_close) = 880.
  const std::size_t rows = static_cast<std::size_t>(std::floor(5000.0 * t_close)) + 1;
  EXPECT_EQ(r.recording.num_rows(), rows);
  EXPECT_NEAR(r.recording.column("time").back(), (rows - 1) / 5000.0, 1e-12);
  // The last accepted step, up to the closure (1e-12 s: the profile's rounding near it).
  EXPECT_LE(r.end_time, t_close + 1e-12) << r.end_time - t_close;
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(lines_of(r.files[0]).size(), 1 + rows);
  std::filesystem::remove_all(dir);
}

// The bearings evaluated on two threads (RunupOptions::threads) give the sequential run bit
// for bit: the short-film Laval run-up through the onset into the oil whip (journals at
// eps ~ 0.98), its channels and its statistics.
TEST(Runup, ThreadedRunIsTheSequentialOne) {
  const Model model = laval_in_films({100.0, 2100.0, 2.0, 12.0, 4.6, 2000.0, ""});
  RunupOptions o = test::quiet();
  const RunupResult sequential = run_runup(model, o);
  o.threads = 2;
  const RunupResult threaded = run_runup(model, o);
  ASSERT_EQ(sequential.status, RunupStatus::kCompleted) << sequential.message;
  ASSERT_EQ(threaded.status, RunupStatus::kCompleted) << threaded.message;
  const std::vector<double> eps = sequential.recording.column("left.eps");
  EXPECT_GT(*std::max_element(eps.begin(), eps.end()), 0.9);  // in the whip
  const std::vector<Channel>& channels = sequential.recording.channels();
  ASSERT_EQ(channels.size(), threaded.recording.channels().size());
  for (std::size_t c = 0; c < channels.size(); ++c)
    EXPECT_EQ(sequential.recording.column(static_cast<int>(c)), threaded.recording.column(static_cast<int>(c))) << channels[c].name;
  EXPECT_EQ(sequential.statistics.steps, threaded.statistics.steps);
  EXPECT_EQ(sequential.statistics.massless_balances, threaded.statistics.massless_balances);
  EXPECT_EQ(sequential.statistics.jacobian_evaluations, threaded.statistics.jacobian_evaluations);
}

// A film that closes on a team member reaches the run as on one thread: the same closure.
TEST(Runup, ThreadedRunReportsTheSequentialFilmClosure) {
  Model model = laval();
  model.bearings[0].bearing = std::make_unique<ClosingBearing>(2.0 * std::numbers::pi * 120.0);
  RunupOptions o = test::quiet();
  o.record = false;
  const RunupResult sequential = run_runup(model, o);
  o.threads = 2;
  const RunupResult threaded = run_runup(model, o);
  ASSERT_EQ(sequential.status, RunupStatus::kFilmClosed) << sequential.message;
  ASSERT_EQ(threaded.status, RunupStatus::kFilmClosed) << threaded.message;
  EXPECT_EQ(threaded.message, sequential.message);
  EXPECT_EQ(threaded.film_closed->time, sequential.film_closed->time);
  EXPECT_EQ(threaded.film_closed->bearing, "left");
}

TEST(Runup, RejectsBadInput) {
  const Model model = laval();
  RunupOptions o = test::quiet();
  RunupSpec bad = model.spec.runup;
  bad.duration = 0.0;
  o.runup = bad;
  EXPECT_THROW(run_runup(model, o), std::invalid_argument);
  bad = model.spec.runup;
  bad.record = {"disk.x"};
  o.runup = bad;
  try {
    run_runup(model, o);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disk.x"), std::string::npos) << e.what();
  }
  o.runup.reset();
  ModelState s = model.rest_state();
  s.q.resize(2);
  o.initial_state = s;
  EXPECT_THROW(run_runup(model, o), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
