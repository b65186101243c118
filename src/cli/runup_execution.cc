// The CLI side of a run-up: options from the context, progress and the outcome's message.
#include "runup_execution.h"

#include <fmt/format.h>

#include <chrono>

#include "stability/operating_point.h"
#include "stop_signal.h"

namespace whirl::cli {

RunupExecution execute_runup(const CommandContext& context, const Model& model,
                             const std::optional<RunupSpec>& runup) {
  RunupOptions options;
  options.runup = runup;
  // Start from the static equilibrium at the start speed (consistent initial conditions);
  // where there is none, from rest with the integrator's settling phase, and say so.
  try {
    ModelWorkspace ws = model.make_workspace();
    options.initial_state = equilibrium_state(model, model.spec.runup.speed_start_hz, ws);
  } catch (const EquilibriumError& e) {
    context.say(fmt::format("whirl: run-up starts from rest: {}", e.what()));
  }
  if (context.has_out()) options.output_dir = context.out().string();
  options.quiet = true;  // the context draws the progress line
  install_stop_handlers();  // Ctrl-C ends the run cleanly; other commands just stop
  options.stop = &stop_requested();
  // Stopped during the start (reading, equilibrium): no settling phase from rest, which
  // polls no flag; the run ends at its first sample and writes what it has.
  if (stop_requested().load()) options.settle_time = 0.0;
  const auto start = std::chrono::steady_clock::now();
  options.progress = [&context, start](const RunupProgress& p) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = p.time > 0 ? wall * (p.duration - p.time) / p.time : 0.0;
    context.progress(fmt::format("run-up t = {:.3f} / {:.3g} s, shaft {:.5g} Hz, {} steps ({:.0f}/s), ETA {:.0f} s",
                                 p.time, p.duration, p.speed_hz, p.steps,
                                 wall > 0 ? p.steps / wall : 0.0, eta));
  };
  RunupExecution run{run_runup(model, options), std::nullopt};
  context.end_progress();
  if (run.result.status != RunupStatus::kCompleted)
    context.say(fmt::format("whirl: run-up {}: {}", to_string(run.result.status), run.result.message));
  try {
    run.analysis = analyze_runup(run.result.recording, model, model.spec.runup.sample_rate);
  } catch (const std::invalid_argument& e) {
    context.say(fmt::format("whirl: no spectrogram: {}", e.what()));
  }
  return run;
}

int runup_exit_code(const RunupResult& result) {
  switch (result.status) {
    case RunupStatus::kCompleted: return kSuccess;
    case RunupStatus::kInterrupted: return kInterrupted;
    case RunupStatus::kFilmClosed:
    case RunupStatus::kSolverFailure: return kNumericalFailure;
  }
  return kNumericalFailure;
}

}  // namespace whirl::cli
