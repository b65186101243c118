// Writers of a cycles analysis (transient/whirl_cycles.h; its JSON is the API's, api/cycles.cc):
// cycles.csv and hopf_branches.csv, and the bifurcation diagram (max eccentricity ratio of
// each film against speed, stable solid, unstable dashed, the equilibrium at its own
// eccentricity, a run-up's envelope when given) drawn by gnuplot.
#pragma once

#include <string>

#include "command_context.h"
#include "runup_envelope.h"
#include "transient/whirl_cycles.h"

namespace whirl::cli {

// cycles.csv, hopf_branches.csv, bifurcation_{stable,unstable,equilibrium}.dat and
// bifurcation.{gp,png,svg}; with a run-up's envelope also runup_envelope.dat, overlaid.
void write_cycles_artifacts(const CommandContext& context, const CyclesResult& result, const std::string& case_name,
                            const RunupEnvelope* envelope = nullptr);

// One line per Hopf point and a count of the cycles, for the terminal.
std::string describe_cycles(const CyclesResult& result);

}  // namespace whirl::cli
