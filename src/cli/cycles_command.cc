// whirl cycles CASE --speeds A:B:N: whirl limit cycles of the case without unbalance at
// constant speeds, their Floquet multipliers, and the Hopf type and fold at each linear onset:
// cycles() of the API, its artifacts and messages.
#include <fmt/format.h>

#include <optional>

#include "command_context.h"
#include "commands.h"
#include "cycles_output.h"
#include "list_option.h"
#include "runup_envelope.h"
#include "api/internal.h"
#include "stop_signal.h"

namespace whirl::cli {
namespace {

struct CyclesCommandOptions {
  CommonOptions common;
  std::string speeds;
  std::string runup;  // a `whirl runup --out` directory whose envelope is overlaid
};

int exit_code(const CycleAnalysis& a) {
  if (a.interrupted()) return kInterrupted;
  return a.ok() ? kSuccess : kNumericalFailure;
}

std::string progress_line(const CyclesProgressInfo& p) {
  if (p.stage == "linear") return fmt::format("cycles: linear analysis {}/{} speeds", p.done, p.total);
  if (p.stage == "branch") return fmt::format("cycles: Hopf branch near {:.5g} Hz, orbit {}/{}", p.speed_hz, p.done + 1, p.total);
  if (p.stage == "settle") return fmt::format("cycles: {:.5g} Hz, settle from rest {}/{}", p.speed_hz, p.done, p.total);
  if (p.stage == "shooting")
    return fmt::format("cycles: {:.5g} Hz, shooting: Newton iteration {}, integration {}/{}", p.speed_hz, p.iteration,
                       p.done + 1, p.total);
  return fmt::format("cycles: {:.5g} Hz ({}/{})", p.speed_hz, p.done + 1, p.total);
}

int run_cycles_command(const CyclesCommandOptions& o) {
  install_stop_handlers();  // Ctrl-C ends the sweep within the current shooting, results kept
  const CommandContext context(o.common);
  const Case c = case_of(context.read_case());
  CyclesRequest request;
  request.speeds_hz = parse_speed_list("--speeds", o.speeds);  // refused before the model is built
  std::optional<RunupEnvelope> envelope;  // read before the long work: a bad file exits 2 first
  if (!o.runup.empty() && !context.has_out())
    throw InputError(fmt::format("--runup = '{}'; expected --out DIR too (the envelope is drawn on the bifurcation diagram)", o.runup));
  if (!o.runup.empty()) envelope = read_runup_envelope(o.runup);
  request.threads = o.common.threads;
  request.stop = &stop_requested();
  request.progress = [&context](const CyclesProgressInfo& p) { context.progress(progress_line(p)); };
  const CycleAnalysis analysis = cycles(c, request);
  context.end_progress();
  const CyclesResult& result = analysis.data().result;
  if (!o.common.json) fmt::print("{}: {}", c.name(), describe_cycles(result));
  if (context.has_out()) write_cycles_artifacts(context, result, c.name(), envelope ? &*envelope : nullptr);
  context.finish("cycles", nlohmann::json::parse(analysis.to_json()));
  for (const CycleValue& v : analysis.cycles())
    if (v.status == "failed") context.warn(fmt::format("whirl: cycle at {:.6g} Hz failed: {}", v.speed_hz, v.message));
  return exit_code(analysis);
}

}  // namespace

void add_cycles_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("cycles", "whirl limit cycles, Floquet stability and Hopf type (no unbalance)");
  auto o = std::make_shared<CyclesCommandOptions>();
  add_common_options(*command, o->common);
  command->add_option("--speeds", o->speeds, "speeds in Hz (> 0, increasing), FROM:TO:COUNT or a,b,c")->required();
  command->add_option("--runup", o->runup,
                      "a `whirl runup --out` directory: its max eps per film against speed overlaid on the diagram");
  command->callback([&action, o] { action = [o] { return run_cycles_command(*o); }; });
}

}  // namespace whirl::cli
