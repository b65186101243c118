// whirl campbell CASE: Campbell diagram and damping map over [campbell].speeds with the
// onset speed of instability: campbell() of the API, its artifacts and messages.
#include <fmt/format.h>

#include "campbell_output.h"
#include "command_context.h"
#include "commands.h"
#include "list_option.h"
#include "api/internal.h"

namespace whirl::cli {
namespace {

struct CampbellCommandOptions {
  CommonOptions common;
  std::string speeds;  // overrides [campbell].speeds
};

int run_campbell_command(const CampbellCommandOptions& o) {
  const CommandContext context(o.common);
  const Case c = case_of(context.read_case());
  const CampbellDiagram diagram = campbell(c, campbell_request(context, o.speeds));
  context.end_progress();
  const CampbellResult& result = diagram.data().result;
  if (!o.common.json) fmt::print("{}: {}", c.name(), describe_onset(result));
  if (context.has_out()) write_campbell_artifacts(context, result, c.name());
  context.finish("campbell", nlohmann::json::parse(diagram.to_json()));
  int failed = 0;
  for (const SpeedStatus& s : result.status)
    if (!s.ok && ++failed <= 3) context.warn("whirl: " + s.message);
  if (failed > 3) context.warn(fmt::format("whirl: ... and {} more speeds failed", failed - 3));
  warn_near_contact(context, campbell_near_contact(result));
  return result.ok() ? kSuccess : kNumericalFailure;
}

}  // namespace

void add_campbell_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("campbell", "Campbell diagram, damping map and onset speed");
  auto o = std::make_shared<CampbellCommandOptions>();
  add_common_options(*command, o->common);
  command->add_option("--speeds", o->speeds, "speeds in Hz (> 0, increasing), FROM:TO:COUNT or a,b,c (default: [campbell].speeds)");
  command->callback([&action, o] { action = [o] { return run_campbell_command(*o); }; });
}

}  // namespace whirl::cli
