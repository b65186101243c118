// whirl modes CASE --speed HZ: eigenvalues of the linearized system at one speed.
#include <fmt/format.h>

#include <cmath>

#include "command_context.h"
#include "commands.h"
#include "list_option.h"
#include "stability/modal_solver.h"
#include "transient/steady_state_linearizer.h"

namespace whirl::cli {
namespace {

struct ModesOptions {
  CommonOptions common;
  double speed_hz = 0.0;
};

int run_modes(const ModesOptions& o) {
  check_speed("--speed", o.speed_hz);
  const CommandContext context(o.common);
  const CaseSpec spec = context.read_case();
  const Model model = build_model(spec);
  const LinearSystem system = make_linearizer(model, linearizer_options(model.spec.campbell))()(o.speed_hz);
  ModalOptions options;
  options.modes = spec.campbell.modes;
  const ModalResult result = solve_modes(system, options);

  nlohmann::json modes = nlohmann::json::array();
  for (const Mode& m : result.modes)
    modes.push_back({{"frequency_hz", m.frequency_hz}, {"real_part", m.real_part},
                     {"damping_ratio", m.damping_ratio},
                     {"log_decrement", std::isfinite(m.log_decrement) ? nlohmann::json(m.log_decrement)
                                                                      : nlohmann::json(nullptr)},
                     {"whirl", to_string(m.whirl)}, {"label", to_string(m.label)}});
  const nlohmann::json summary = {{"case", spec.name},     {"speed_hz", o.speed_hz},
                                  {"modes", modes},        {"stable", result.stable()},
                                  {"status", to_string(result.status)}, {"message", result.message}};
  if (!o.common.json && !o.common.quiet) {
    fmt::print("{} at {:.6g} Hz: {} ({} path)\n", spec.name, o.speed_hz,
               result.stable() ? "stable" : "UNSTABLE",
               result.method == ModalMethod::kDense ? "dense" : "sparse");
    fmt::print("{:>4} {:>14} {:>14} {:>12} {:>12}  {:<9} {}\n", "mode", "frequency[Hz]", "Re[1/s]",
               "zeta", "log.dec", "whirl", "label");
    for (size_t i = 0; i < result.modes.size(); ++i) {
      const Mode& m = result.modes[i];
      fmt::print("{:>4} {:>14.6g} {:>14.6g} {:>12.5g} {:>12.5g}  {:<9} {}\n", i, m.frequency_hz + 0.0,
                 m.real_part, m.damping_ratio, m.log_decrement, to_string(m.whirl), to_string(m.label));
    }
  }
  context.finish("modes", summary);
  if (!result.ok()) throw NumericalFailure(fmt::format("eigen-solution at {} Hz: {}", o.speed_hz, result.message));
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
