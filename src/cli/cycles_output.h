// Writers of a cycles analysis (transient/whirl_cycles.h; its JSON is the API's, api/cycles.cc):
// cycles.csv and hopf_branches.csv, and the bifurcation diagram (max eccentricity ratio of
// each film against speed, stable solid, unstable dashed) drawn by gnuplot.
#pragma once

#include <string>

#include "command_context.h"
#include "transient/whirl_cycles.h"

namespace whirl::cli {

// cycles.csv, hopf_branches.csv, bifurcation_{stable,unstable,equilibrium}.dat and
// bifurcation.{gp,png,svg}.
void write_cycles_artifacts(const CommandContext& context, const CyclesResult& result, const std::string& case_name);

// One line per Hopf point and a count of the cycles, for the terminal.
std::string describe_cycles(const CyclesResult& result);

}  // namespace whirl::cli
