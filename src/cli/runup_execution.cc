// The CLI side of a run-up (runup_of_model, api/internal.h): --out, Ctrl-C, the progress line.
#include "runup_execution.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <optional>

#include "stop_signal.h"

namespace whirl::cli {

RunupRequest runup_request(const CommandContext& context) {
  RunupRequest request;
  if (context.has_out()) request.output_dir = context.out().string();
  install_stop_handlers();  // Ctrl-C ends the run cleanly; other commands just stop
  request.stop = &stop_requested();
  request.threads = context.options().threads;
  request.note = [&context](const std::string& text) { context.say("whirl: " + text); };
  // The clock starts at the first report: verify makes the request before its Campbell sweep.
  auto start = std::make_shared<std::optional<std::chrono::steady_clock::time_point>>();
  request.progress = [&context, start](const RunupProgressInfo& p) {
    const auto now = std::chrono::steady_clock::now();
    if (!*start) *start = now;
    const double wall = std::chrono::duration<double>(now - **start).count();
    const double eta = p.time_s > 0 ? wall * (p.duration_s - p.time_s) / p.time_s : 0.0;
    context.progress(fmt::format("run-up t = {:.3f} / {:.3g} s, shaft {:.5g} Hz, {} steps ({:.0f}/s), ETA {:.0f} s",
                                 p.time_s, p.duration_s, p.speed_hz, p.steps,
                                 wall > 0 ? p.steps / wall : 0.0, eta));
  };
  return request;
}

RunupExecution execute_runup(const CommandContext& context, const Model& model,
                             const std::optional<RunupSpec>& runup) {
  RunupRecord::Data data = runup_of_model(model, runup_request(context), runup);
  context.end_progress();
  // The failure's message went to request.note, which --quiet silences; it must not be hidden.
  if (context.options().quiet && runup_exit_code(data.result) == kNumericalFailure)
    context.warn(fmt::format("whirl: run-up {}: {}", to_string(data.result.status), data.result.message));
  return {std::move(data.result), std::move(data.analysis)};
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
