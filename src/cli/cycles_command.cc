// whirl cycles CASE --speeds A:B:N: whirl limit cycles of the case without unbalance at
// constant speeds, their Floquet multipliers, and the Hopf type and fold at each linear onset.
#include <fmt/format.h>

#include "command_context.h"
#include "commands.h"
#include "cycles_output.h"
#include "list_option.h"
#include "stop_signal.h"

namespace whirl::cli {
namespace {

struct CyclesCommandOptions {
  CommonOptions common;
  std::string speeds;
};

int exit_code(const CyclesResult& r) {
  if (r.interrupted) return kInterrupted;
  for (const WhirlCycle& c : r.cycles)
    if (c.status == CycleStatus::kFailed) return kNumericalFailure;
  return r.campbell.ok() ? kSuccess : kNumericalFailure;
}

int run_cycles_command(const CyclesCommandOptions& o) {
  install_stop_handlers();  // Ctrl-C ends the sweep within the current shooting, results kept
  const CommandContext context(o.common);
  const CaseSpec spec = context.read_case();
  CampbellOptions campbell;
  campbell.speeds_hz = parse_speed_list("--speeds", o.speeds);  // refused before the model is built
  campbell.modal.modes = spec.campbell.modes;
  campbell.threads = o.common.threads;
  campbell.progress = [&context](int done, int total) {
    context.progress(fmt::format("cycles: linear analysis {}/{} speeds", done, total));
  };
  const Model model = autonomous_model(spec);
  CycleOptions options;
  options.stop = &stop_requested();
  options.progress = [&context](const CycleProgress& p) {
    context.progress(p.stage == "branch"
                         ? fmt::format("cycles: Hopf branch near {:.5g} Hz, orbit {}/{}", p.speed_hz, p.done + 1, p.total)
                         : fmt::format("cycles: {:.5g} Hz ({}/{})", p.speed_hz, p.done + 1, p.total));
  };
  const CyclesResult result = analyse_cycles(model, campbell, options);
  context.end_progress();
  nlohmann::json summary = cycles_json(result);
  summary["case"] = spec.name;
  if (!o.common.json && !o.common.quiet) fmt::print("{}: {}", spec.name, describe_cycles(result));
  if (context.has_out()) write_cycles_artifacts(context, result, spec.name);
  context.finish("cycles", summary);
  for (const WhirlCycle& c : result.cycles)
    if (c.status == CycleStatus::kFailed) context.say(fmt::format("whirl: cycle at {:.6g} Hz failed: {}", c.speed_hz, c.message));
  return exit_code(result);
}

}  // namespace

void add_cycles_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("cycles", "whirl limit cycles, Floquet stability and Hopf type (no unbalance)");
  auto o = std::make_shared<CyclesCommandOptions>();
  add_common_options(*command, o->common);
  command->add_option("--speeds", o->speeds, "speeds in Hz (> 0, increasing), FROM:TO:COUNT or a,b,c")->required();
  command->callback([&action, o] { action = [o] { return run_cycles_command(*o); }; });
}

}  // namespace whirl::cli
