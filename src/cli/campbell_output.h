// Writers of a Campbell sweep (its JSON is campbell_json, api/internal.h): a CSV series, and the
// Campbell diagram and damping map drawn by gnuplot. Shared by campbell, verify and screen.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "command_context.h"
#include "api/internal.h"

namespace whirl::cli {

// A sweep's request: the speeds of --speeds (else the case's), threads from the context and
// its progress line ("campbell: 12/40 speeds").
CampbellRequest campbell_request(const CommandContext& context, const std::string& speeds_override = "");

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
