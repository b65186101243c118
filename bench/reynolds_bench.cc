// Reynolds film benchmarks: microseconds per pressure solve (with assembly and loads),
// cold and warm-started, for the grids 36x8 .. 128x32, both solvers and every cavitation
// law; and force + the finite-difference Jacobian that Bearing::coefficients takes of one
// film (positions and velocities, central differences: 1 + 2 x 4 = 9 solves) at 48x12.
//
// Problem: plain film, L/D = 0.56, c/R = 1e-3, eps = 0.6, journal at 1000 rad/s (the oil
// whip's film of BM_ReynoldsWhipSolve is described there).
// warm: consecutive solves at positions about 1e-3 c apart in random directions (as the
// iterates of a time step), on one workspace; 64 of them in a fixed order, so that the
// start field's fit through the last three solutions (field_history.h) gets no free answer
// from a repeating pattern (two alternating positions it would reproduce exactly). cold: a
// fresh workspace per solve (includes its allocation and, for KLU, the symbolic analysis).
// Targets on the development machine (issue #3): <= 15 us warm at 48x12, <= 40 us at
// 64x16, and <= 250 us for force + Jacobian at 48x12. Configure with -DWHIRL_NATIVE=ON for
// -march=native figures (the context line "whirl_build" says which build ran).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "film/reynolds_film.h"

namespace whirl {
namespace {

constexpr int kGrids[5][2] = {{36, 8}, {48, 12}, {64, 16}, {96, 24}, {128, 32}};

FilmSpec bench_film(int grid, CavitationKind cav) {
  FilmSpec s;
  s.radius = 0.009;
  s.length = 0.56 * 2 * s.radius;
  s.clearance = 9e-6;
  s.viscosity = 6.4e-3;
  s.model = FilmModelKind::kReynolds;
  s.cavitation = cav;
  s.n_phi = kGrids[grid][0];
  s.n_x = kGrids[grid][1];
  return s;
}

FilmKinematics bench_state(const FilmSpec& s, const Eigen::Vector2d& shift = Eigen::Vector2d::Zero()) {
  FilmKinematics k;
  k.eccentricity = s.clearance * (0.6 * Eigen::Vector2d(std::cos(-1.0), std::sin(-1.0)) + shift);
  k.omega_inner = 1000.0;
  return k;
}

// The warm solves' states: 0.75e-3 c from the base position in random directions (fixed
// seed), so that consecutive ones are 0.95e-3 c apart on average.
std::vector<FilmKinematics> warm_states(const FilmSpec& s) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::vector<FilmKinematics> k;
  for (int i = 0; i < 64; ++i) {
    const double a = angle(random);
    k.push_back(bench_state(s, 0.75e-3 * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
  return k;
}

const char* cavitation_label(int c) {
  return c == 0 ? "gumbel" : c == 1 ? "reynolds" : "smooth";
}

// Args: grid index, solver (0 PSOR, 1 KLU), cavitation (0 gumbel, 1 reynolds, 2 smooth),
// warm (0/1).
void BM_ReynoldsSolve(benchmark::State& st) {
  const int grid = static_cast<int>(st.range(0));
  const auto solver = st.range(1) == 0 ? ReynoldsSolverKind::kPsor : ReynoldsSolverKind::kKlu;
  const auto cav = static_cast<CavitationKind>(st.range(2));
  const bool warm = st.range(3) != 0;
  const FilmSpec s = bench_film(grid, cav);
  auto film = make_reynolds_film(s, {.solver = solver});
  const std::vector<FilmKinematics> k = warm_states(s);
  auto ws = film->make_workspace();
  film->compute(k.back(), *ws);
  long n = 0;
  double iterations = 0.0;
  for (auto _ : st) {
    if (!warm) ws = film->make_workspace();
    benchmark::DoNotOptimize(film->compute(k[n % k.size()], *ws));
    iterations += reynolds_solve_stats(*ws).iterations;
    ++n;
  }
  st.counters["iterations"] = iterations / std::max(n, 1L);
  st.SetLabel(std::to_string(kGrids[grid][0]) +
              "x" + std::to_string(kGrids[grid][1]) + " " +
              (solver == ReynoldsSolverKind::kPsor ? "psor" : "klu") + " " +
              cavitation_label(static_cast<int>(st.range(2))) + (warm ? " warm" : " cold"));
}

void solve_args(benchmark::internal::Benchmark* b) {
  for (int warm : {1, 0}) {
    for (int solver : {0, 1}) {
      for (int cav : {0, 1, 2}) {
        for (int grid = 0; grid < 5; ++grid) b->Args({grid, solver, cav, warm});
      }
    }
  }
}
BENCHMARK(BM_ReynoldsSolve)->Apply(solve_args)->Unit(benchmark::kMicrosecond);

// The run-up's hard case (issue 19): the Laval rotor's film (R 9 mm, L 10 mm, c = 3.58e-3 R)
// in the oil whip, gap grid, smooth cavitation, at eps 0.99 whirling at 0.45 of the shaft's
// 6000 rad/s (the squeeze nearly cancels the wedge); warm solves 0.75e-3 c apart in random
// directions as above. Args: grid index (1: 48x12, 3: 96x24), solver (0 PSOR, 1 KLU).
void BM_ReynoldsWhipSolve(benchmark::State& st) {
  const int grid = static_cast<int>(st.range(0));
  const auto solver = st.range(1) == 0 ? ReynoldsSolverKind::kPsor : ReynoldsSolverKind::kKlu;
  FilmSpec s = bench_film(grid, CavitationKind::kSmooth);
  s.length = 0.010;
  s.clearance = 3.58e-3 * s.radius;
  s.phi_grid = PhiGridKind::kGap;
  auto film = make_reynolds_film(s, {.solver = solver});
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::vector<FilmKinematics> k;
  for (int i = 0; i < 64; ++i) {
    const double a = angle(random);
    FilmKinematics ki;
    ki.omega_inner = 6000.0;
    ki.eccentricity = s.clearance * (0.99 * Eigen::Vector2d(std::cos(-1.0), std::sin(-1.0)) +
                                     0.75e-3 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    ki.eccentricity_rate = 0.45 * ki.omega_inner * Eigen::Vector2d(-ki.eccentricity.y(), ki.eccentricity.x());
    k.push_back(ki);
  }
  auto ws = film->make_workspace();
  film->compute(k.back(), *ws);
  long n = 0;
  double iterations = 0.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(film->compute(k[n % k.size()], *ws));
    iterations += reynolds_solve_stats(*ws).iterations;
    ++n;
  }
  st.counters["iterations"] = iterations / std::max(n, 1L);
  st.SetLabel(std::to_string(kGrids[grid][0]) + "x" + std::to_string(kGrids[grid][1]) +
              (solver == ReynoldsSolverKind::kPsor ? " psor" : " klu") + " smooth gap eps 0.99 warm");
}
BENCHMARK(BM_ReynoldsWhipSolve)
    ->ArgsProduct({{1, 3}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Force and the central-difference Jacobian with respect to the eccentricity (2) and its
// rate (2), with the steps and in the order of Bearing::coefficients (bearing.cc: 1e-4 c
// and 1e-4 c Omega; position j, then velocity j): 9 warm solves at 48x12, PSOR.
void BM_ReynoldsForceAndJacobian(benchmark::State& st) {
  const auto cav = static_cast<CavitationKind>(st.range(0));
  const FilmSpec s = bench_film(1, cav);
  auto film = make_reynolds_film(s, {.solver = ReynoldsSolverKind::kPsor});
  auto ws = film->make_workspace();
  const FilmKinematics k0 = bench_state(s);
  const double de = 1e-4 * s.clearance, dv = de * k0.omega_inner;
  film->compute(k0, *ws);
  Eigen::Matrix2d stiffness, damping;
  const auto column = [&](auto perturb, double step) {
    FilmKinematics kp = k0, km = k0;
    perturb(kp, step);
    perturb(km, -step);
    return Eigen::Vector2d(
        (film->compute(kp, *ws).force_on_inner - film->compute(km, *ws).force_on_inner) /
        (2 * step));
  };
  for (auto _ : st) {
    const FilmLoads f0 = film->compute(k0, *ws);
    for (int j = 0; j < 2; ++j) {
      stiffness.col(j) = column([j](FilmKinematics& k, double d) { k.eccentricity[j] += d; }, de);
      damping.col(j) =
          column([j](FilmKinematics& k, double d) { k.eccentricity_rate[j] += d; }, dv);
    }
    benchmark::DoNotOptimize(f0);
    benchmark::DoNotOptimize(stiffness);
    benchmark::DoNotOptimize(damping);
  }
  st.SetLabel(std::string("48x12 psor ") + cavitation_label(static_cast<int>(st.range(0))) +
              ", 9 solves");
}
BENCHMARK(BM_ReynoldsForceAndJacobian)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace whirl

// The figures depend on the instruction set the library was compiled for: say which.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
#if defined(__AVX2__)
  benchmark::AddCustomContext("whirl_build", "AVX2 or better throughout (e.g. WHIRL_NATIVE=ON)");
#else
  benchmark::AddCustomContext("whirl_build",
                              "x86-64 baseline, SOR loops cloned for x86-64-v4 and x86-64-v3");
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
