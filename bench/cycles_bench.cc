// Whirl limit cycle benchmark (transient/whirl_cycles.h): one cycle of the Laval rotor of
// paper App. A.1 without unbalance at 300 Hz (above the linear onset), from a settle from
// rest (150 shaft revolutions at run-up tolerances) and Newton shooting with the monodromy
// by differences, with short films and with the shipped case's Reynolds 48x12 films (gap
// grid, smooth cavitation). Targets (issue 18): <= 2 s and <= 10 s; the transient-steady-
// state Campbell it replaces settles 45-80 s per speed above the onset. And one cycle of the
// rigid rotor in a floating ring bearing (cases/rigid_rotor_floating_ring.toml) at 1200 Hz.
// Counters: Newton iterations, the trivial multiplier's distance from 1, the monodromy's
// flow-direction error.
#include <benchmark/benchmark.h>

#include <string>

#include "io/case_reader.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

void run(benchmark::State& state, const std::vector<std::string>& overrides, const std::string& name = "laval_circular",
         double speed_hz = 300.0) {
  const Model model = autonomous_model(read_case(std::string(WHIRL_SOURCE_DIR) + "/cases/" + name + ".toml", overrides));
  WhirlCycle c;
  for (auto _ : state) {
    RotorCycleFlow flow(model, speed_hz);
    c = find_cycle(flow, std::nullopt, true, CycleOptions{});
  }
  if (c.status != CycleStatus::kConverged) state.SkipWithError(c.message.c_str());
  state.counters["newton_iterations"] = c.newton_iterations;
  state.counters["trivial_distance"] = c.floquet.trivial_distance;
  state.counters["flow_direction_error"] = c.flow_direction_error;
}

void BM_FloatingRingCycle(benchmark::State& state) { run(state, {}, "rigid_rotor_floating_ring", 1200.0); }
BENCHMARK(BM_FloatingRingCycle)->Unit(benchmark::kSecond)->Iterations(3);

void BM_LavalCycleShort(benchmark::State& state) {
  run(state, {"bearings.0.film.model=short", "bearings.1.film.model=short", "bearings.0.film.cavitation=gumbel",
              "bearings.1.film.cavitation=gumbel"});
}
BENCHMARK(BM_LavalCycleShort)->Unit(benchmark::kSecond)->Iterations(3);

void BM_LavalCycleReynolds(benchmark::State& state) { run(state, {}); }
BENCHMARK(BM_LavalCycleReynolds)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
