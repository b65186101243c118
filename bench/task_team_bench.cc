// TaskTeam hand-off: two tasks of a fixed amount of arithmetic (about a short film solve,
// ~10 us, and a Reynolds 48x12 one, ~40 us) per loop, on a team of 1 or 2 threads. The
// hand-off's cost is the 2-thread time minus half the 1-thread time.
#include <benchmark/benchmark.h>

#include "parallel/task_team.h"

namespace whirl {
namespace {

// About `work` x 1 ns of dependent multiply-adds.
double spin_work(long work, double seed) {
  double x = seed;
  for (long k = 0; k < work; ++k) x = x * 0.999999 + 1e-9;
  return x;
}

void BM_TaskTeamTwoTasks(benchmark::State& state) {
  TaskTeam team(static_cast<int>(state.range(0)));
  const long work = state.range(1);
  double out[2] = {1.0, 2.0};
  for (auto _ : state) {
    team.run(2, [&](int i) { out[i] = spin_work(work, out[i]); });
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_TaskTeamTwoTasks)->ArgsProduct({{1, 2}, {2500, 10000}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
