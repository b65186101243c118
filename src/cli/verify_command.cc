// whirl verify CASE: does the linear onset of instability (Campbell sweep) match the onset of
// subsynchronous whirl in the nonlinear run-up? Exit code 1 when it does not.
#include <fmt/format.h>

#include "api/case_requirements.h"
#include "command_context.h"
#include "commands.h"
#include "stop_signal.h"
#include "verify_output.h"

namespace whirl::cli {
namespace {

int run_verify(const CommonOptions& options) {
  install_stop_handlers();  // before anything: a signal during the start keeps what exists
  const CommandContext context(options);
  const CaseSpec spec = context.read_case();
  require_case_parts(spec, "verify", {.runup = true, .campbell_speeds = true});
  const Model model = build_model(spec);
  const VerifyReport report = verify_model(context, model);
  if (!options.json && !options.quiet)
    fmt::print("{}\n", describe_verify(spec.name, report.outcome, spec.verify.tolerance));
  context.finish("verify", report.summary);
  return report.exit_code;
}

}  // namespace

void add_verify_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("verify", "compare the linear onset with the run-up onset");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*command, *options);
  command->callback([&action, options] { action = [options] { return run_verify(*options); }; });
}

}  // namespace whirl::cli
