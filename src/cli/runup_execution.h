// Running a case's run-up from the CLI (runup and verify): initial state, progress line,
// Ctrl-C, the spectrogram analysis, and the exit code of the outcome.
#pragma once

#include <optional>

#include "command_context.h"
#include "api/internal.h"

namespace whirl::cli {

struct RunupExecution {
  RunupResult result;
  std::optional<RunupAnalysis> analysis;  // absent when the recording is too short
};

// A run-up's request on the context: --out/runup.csv, the progress line on stderr, a clean
// stop on SIGINT/SIGTERM (the handlers installed here).
RunupRequest runup_request(const CommandContext& context);

// Starts from the static equilibrium at the start speed, streams the channels to --out/runup.csv (if --out), shows progress on stderr, stops
// cleanly on SIGINT/SIGTERM, and analyses what was recorded, whatever the outcome.
// runup: replaces the case's [runup] (verify's, with the seeding perturbation on).
RunupExecution execute_runup(const CommandContext& context, const Model& model,
                             const std::optional<RunupSpec>& runup = std::nullopt);

// 0 completed; 3 film closed or solver failure; 130 interrupted (the results are kept).
int runup_exit_code(const RunupResult& result);

}  // namespace whirl::cli
