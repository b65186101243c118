// Whirl limit cycles by shooting (transient/whirl_cycles.h) on a rotor in a full-floating
// ring bearing (cases/rigid_rotor_floating_ring.toml: the state holds the ring's position,
// velocity and speed), checked against what nobody in the shooting wrote: a long
// constant-speed run-up of the same DAE at tight tolerances (the motion it settles on, its
// spectrum: one whirl, no second frequency) and the flow's direction as the trivial
// multiplier's eigenvector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/case_reader.h"
#include "model/model.h"
#include "stability/operating_point.h"
#include "stability/spectral_peaks.h"
#include "support/runup_options.h"
#include "transient/runup.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

const std::string kCase = std::string(WHIRL_SOURCE_DIR) + "/cases/rigid_rotor_floating_ring.toml";
constexpr double kSpeedHz = 1200.0;  // above the inner-film (315 Hz) and ring-whirl (925 Hz) onsets

Model floating_ring_model(const std::vector<std::string>& overrides = {}) {
  return autonomous_model(read_case(kCase, overrides));
}

double film_eps(const WhirlCycle& c, const std::string& film) {
  for (const FilmEccentricity& f : c.max_eps)
    if (f.film == film) return f.value;
  ADD_FAILURE() << "no film " << film;
  return 0.0;
}

// The run-up's last `window` seconds: max eps of each film, the ring speed's mean and the
// relative journal motion's strongest frequencies.
struct Settled {
  double inner = 0.0, outer = 0.0, ring_speed_hz = 0.0;
  MotionFrequencies frequencies;
};

Settled settled_tail(const RunupResult& r, double window) {
  const std::vector<double> t = r.recording.column(0);
  const std::vector<double> inner = r.recording.column("ring.inner.eps"), outer = r.recording.column("ring.outer.eps");
  const std::vector<double> speed = r.recording.column("ring.ring.speed"), y = r.recording.column("ring.relative.y");
  std::size_t first = 0;
  while (t[first] < t.back() - window) ++first;
  Settled s;
  for (std::size_t i = first; i < t.size(); ++i) {
    s.inner = std::max(s.inner, inner[i]);
    s.outer = std::max(s.outer, outer[i]);
    s.ring_speed_hz += speed[i] / (t.size() - first);
  }
  s.frequencies = motion_frequencies({y.begin() + first, y.end()}, t[1] - t[0]);
  return s;
}

// Issue 18 item 5 with the check of item 2 (max eps of each film within 0.005, whirl
// frequency within 1 %): at 1200 Hz the motion is periodic, one whirl of journal and ring at
// 0.66 x the shaft speed, and the shooting's cycle is the one a 1 s constant-speed run-up
// from the equilibrium, seeded, settles on.
TEST(CyclesFloatingRing, CycleAt1200HzMatchesTheSettledRunup) {
  const Model model = floating_ring_model();
  RotorCycleFlow flow(model, kSpeedHz);
  const WhirlCycle c = find_cycle(flow, std::nullopt, true, CycleOptions{});
  ASSERT_EQ(c.status, CycleStatus::kConverged) << c.message;
  EXPECT_EQ(flow.dimension(), 9);  // journal and ring (y, z, their velocities), ring speed
  EXPECT_LT(c.flow_direction_error, 1e-3);
  EXPECT_LT(c.floquet.trivial_distance, 1e-2);
  EXPECT_TRUE(c.stable);
  ModelWorkspace ws = model.make_workspace();
  RunupOptions start = test::quiet();
  start.initial_state = equilibrium_state(model, kSpeedHz, ws);
  const RunupResult run = run_runup(model, start);
  ASSERT_EQ(run.status, RunupStatus::kCompleted) << run.message;
  const Settled s = settled_tail(run, 0.3);
  EXPECT_NEAR(film_eps(c, "ring.inner"), s.inner, 0.005);
  EXPECT_NEAR(film_eps(c, "ring.outer"), s.outer, 0.005);
  EXPECT_NEAR(c.whirl_frequency_hz, s.frequencies.strongest_hz, 0.01 * c.whirl_frequency_hz);
  EXPECT_EQ(s.frequencies.second_hz, 0.0) << "the run-up shows a second whirl: not periodic";
  const ModelState on_cycle = flow.expand(c.x0);
  EXPECT_NEAR(on_cycle.ring_speed(0) / (2 * std::numbers::pi), s.ring_speed_hz, 0.005 * s.ring_speed_hz);
}

// Without the shooting (a state above max_shooting_dimension, as the turbocharger's) the
// settle's tail alone decides: this periodic whirl must not be called quasi-periodic.
TEST(CyclesFloatingRing, PeriodicWhirlIsNotQuasiPeriodicWithoutTheShooting) {
  const Model model = floating_ring_model();
  RotorCycleFlow flow(model, kSpeedHz);
  CycleOptions options;
  options.max_shooting_dimension = 4;
  const WhirlCycle c = find_cycle(flow, std::nullopt, true, options, 150.0);
  EXPECT_EQ(c.status, CycleStatus::kFailed) << c.message;
  EXPECT_NE(c.message.find("not attempted: the state has 9 components"), std::string::npos) << c.message;
  EXPECT_TRUE(c.frequencies_hz.empty());
}

}  // namespace
}  // namespace whirl
