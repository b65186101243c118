// Run-up benchmark: the Laval/Jeffcott rotor of paper App. A.1 (disk 2.5 kg on a massless
// shaft of 6e6 N/m, massless journals, two short bearings R = 9 mm, L = 10 mm,
// c = 3.58e-3 R, eta = 6.4 mPa s, unbalance 10e-6 kg m, gravity) through the cosine ramp
// of eq. (A1): 100 Hz held until 2 s, 2100 Hz at 12 s; channels at 10 kHz streamed to a
// CSV. Target: <= 10 s wall for the 12 s. Counters: IDA steps, error-test failures,
// nonlinear iterations and convergence failures, Jacobian and residual evaluations.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "support/laval_case.h"
#include "support/runup_options.h"
#include "transient/runup.h"

namespace whirl {
namespace {

// The profile of the file comment: eq. (A1), 100 Hz until 2 s, 2100 Hz at 12 s.
CaseSpec laval_short() {
  return test::laval_case({.name = "laval-short-bench", .runup = R"(profile = "cosine"
speed_start = 100
speed_end = 2100
hold = 2.0
ramp_end = 12.0
duration = 12.0
sample_rate = 10000
)"});
}

// duration: simulated seconds of the 12 s profile; massless_mass: RunupOptions::massless_mass.
void run(benchmark::State& state, double duration, double massless_mass) {
  const Model model = build_model(laval_short());
  const auto dir = std::filesystem::temp_directory_path() / "whirl_runup_bench";
  std::filesystem::create_directories(dir);
  RunupOptions o = test::quiet();
  o.output_dir = dir.string();
  o.massless_mass = massless_mass;
  RunupSpec spec = model.spec.runup;
  spec.duration = duration;
  o.runup = spec;
  RunupResult r;
  for (auto _ : state) r = run_runup(model, o);
  if (r.status != RunupStatus::kCompleted) state.SkipWithError(r.message.c_str());
  state.counters["steps"] = static_cast<double>(r.statistics.steps);
  state.counters["error_test_failures"] = static_cast<double>(r.statistics.error_test_failures);
  state.counters["nonlinear_iterations"] = static_cast<double>(r.statistics.nonlinear_iterations);
  state.counters["nonlinear_conv_failures"] = static_cast<double>(r.statistics.nonlinear_convergence_failures);
  state.counters["jacobian_evaluations"] = static_cast<double>(r.statistics.jacobian_evaluations);
  state.counters["residual_evaluations"] = static_cast<double>(r.statistics.residual_evaluations);
  state.counters["simulated_s"] = r.end_time;
  std::filesystem::remove_all(dir);
}

// The paper's massless journals, through the hold and the whirl onset (~3.6 s, 227 Hz).
// Beyond ~4.3 s the oil whip drives the massless-journal DAE with the pi-film to an
// impasse (see RunupOptions::massless_mass).
void BM_LavalShortOnsetMassless(benchmark::State& state) { run(state, 4.0, 0.0); }
BENCHMARK(BM_LavalShortOnsetMassless)->Unit(benchmark::kSecond)->Iterations(1);

// The whole 12 s run-up with 10 g on each journal DOF (0.4 % of the disk), which carries
// the oil whip up to eccentricity ratios ~0.99.
void BM_LavalShortRunup(benchmark::State& state) { run(state, 12.0, 0.01); }
BENCHMARK(BM_LavalShortRunup)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
