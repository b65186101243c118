// whirl modes CASE --speed HZ: eigenvalues of the linearized system at one speed (modes() of
// the API, printed).
#include <fmt/format.h>

#include "command_context.h"
#include "commands.h"
#include "list_option.h"
#include "api/internal.h"

namespace whirl::cli {
namespace {

struct ModesOptions {
  CommonOptions common;
  double speed_hz = 0.0;
};

int run_modes(const ModesOptions& o) {
  check_speed("--speed", o.speed_hz);
  const CommandContext context(o.common);
  const Case c = case_of(context.read_case());
  const ModesAtSpeed result = modes(c, o.speed_hz);
  if (!o.common.json) {
    fmt::print("{} at {:.6g} Hz: {} ({} path)\n", c.name(), o.speed_hz, result.stable ? "stable" : "UNSTABLE",
               result.method);
    fmt::print("{:>4} {:>14} {:>14} {:>12} {:>12}  {:<9} {}\n", "mode", "frequency[Hz]", "Re[1/s]",
               "zeta", "log.dec", "whirl", "label");
    for (size_t i = 0; i < result.modes.size(); ++i) {
      const ModeValue& m = result.modes[i];
      fmt::print("{:>4} {:>14.6g} {:>14.6g} {:>12.5g} {:>12.5g}  {:<9} {}\n", i, m.frequency_hz + 0.0,
                 m.real_part, m.damping_ratio, m.log_decrement, m.whirl, m.label);
    }
  }
  context.finish("modes", nlohmann::json::parse(result.to_json()));
  warn_near_contact(context, result.near_contact);
  if (!result.ok) throw NumericalFailure(fmt::format("eigen-solution at {} Hz: {}", o.speed_hz, result.message));
  return kSuccess;
}

}  // namespace

void add_modes_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("modes", "eigenvalues of the linearized system at one speed");
  auto o = std::make_shared<ModesOptions>();
  add_common_options(*command, o->common);
  command->add_option("--speed", o->speed_hz, "running speed, Hz (> 0)")->required()->check(CLI::Range(0.0, 1e9));
  command->callback([&action, o] { action = [o] { return run_modes(*o); }; });
}

}  // namespace whirl::cli
