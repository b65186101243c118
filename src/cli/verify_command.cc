// whirl verify CASE: does the linear onset of instability (Campbell sweep) match the onset of
// subsynchronous whirl in the nonlinear run-up? Exit code 1 when it does not.
#include <fmt/format.h>

#include "command_context.h"
#include "commands.h"
#include "verify_output.h"

namespace whirl::cli {
namespace {

int run_verify(const CommonOptions& options) {
  const CommandContext context(options);
  const CaseSpec spec = context.read_case();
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
