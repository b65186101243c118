// Writers of a Campbell sweep (its JSON is campbell_json, api/internal.h): a CSV series, and the
// Campbell diagram and damping map drawn by gnuplot. Shared by campbell, verify and screen.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "command_context.h"
#include "api/internal.h"

namespace whirl::cli {

// The progress line of a Campbell sweep on the context: "campbell: 12/40 speeds".
std::function<void(int, int)> campbell_progress(const CommandContext& context);

// campbell.csv, campbell_modes.dat, campbell.{png,svg} (frequencies with 1X and 0.5X,
// forward solid, backward dashed, onset marked) and damping.{png,svg} (damping ratio,
// zero line, onset marked).
void write_campbell_artifacts(const CommandContext& context, const CampbellResult& result,
                              const std::string& case_name);

// The sweep of the case's [campbell] section (or --speeds), threads and progress from the
// context, linearized as the case says.
CampbellResult sweep_campbell(const CommandContext& context, const Model& model,
                              const std::string& speeds_override = "");

// One line per crossing and the onset, for the terminal.
std::string describe_onset(const CampbellResult& result);

}  // namespace whirl::cli
