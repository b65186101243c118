// whirl verify CASE [CASE ...]: does the linear analysis (Campbell sweep) match the whirl of
// the nonlinear run-up, per case? Exit code 1 when any case disagrees, 3 when one fails
// numerically; every case is read and checked (exit 2) before the first analysis runs.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>

#include "api/case_requirements.h"
#include "command_context.h"
#include "commands.h"
#include "io/input_error.h"
#include "output_check.h"
#include "stop_signal.h"
#include "verify_junit.h"
#include "verify_output.h"

namespace whirl::cli {
namespace {

struct VerifyArguments {
  CommonOptions common;
  std::vector<std::string> more_cases;
  std::string junit;  // --junit FILE, "" : none
};

// The context of one case: with several cases, --out DIR/<case file stem> and no --json.
CommonOptions case_options(const VerifyArguments& a, const std::string& file, bool several) {
  CommonOptions o = a.common;
  o.case_file = file;
  if (several) {
    o.json = false;
    if (!o.out_dir.empty()) o.out_dir = (std::filesystem::path(o.out_dir) / std::filesystem::path(file).stem()).string();
  }
  return o;
}

// With several cases, --out DIR/<stem> must differ per case: two files of the same stem
// (a/base.toml, b/base.toml) would write into one directory, the second over the first.
void require_distinct_out_dirs(const VerifyArguments& a, const std::vector<std::string>& files) {
  std::map<std::string, std::string> first_of_stem;
  for (const std::string& file : files) {
    const auto [it, fresh] = first_of_stem.emplace(std::filesystem::path(file).stem().string(), file);
    if (!fresh)
      throw InputError(fmt::format("--out = '{}'; {} and {} would both write {}/{}: expected case files of "
                                   "distinct names with --out (or one verify per case)",
                                   a.common.out_dir, it->second, file, a.common.out_dir, it->first));
  }
}

// Worst of the codes: numerical failure over disagreement; an interruption ends the run.
int combined_exit_code(int so_far, int code) {
  if (so_far == kInterrupted || code == kInterrupted) return kInterrupted;
  if (so_far == kNumericalFailure || code == kNumericalFailure) return kNumericalFailure;
  return std::max(so_far, code);
}

int run_verify(const VerifyArguments& arguments) {
  install_stop_handlers();  // before anything: a signal during the start keeps what exists
  std::vector<std::string> files{arguments.common.case_file};
  files.insert(files.end(), arguments.more_cases.begin(), arguments.more_cases.end());
  const bool several = files.size() > 1;
  if (several && !arguments.common.out_dir.empty()) require_distinct_out_dirs(arguments, files);
  if (!arguments.junit.empty()) check_output_file("--junit", arguments.junit);
  std::vector<CaseSpec> specs;  // all read and checked before any long work
  for (const std::string& file : files) {
    const CommandContext context(case_options(arguments, file, several));
    specs.push_back(context.read_case());
    require_case_parts(specs.back(), "verify", {.runup = true, .campbell_speeds = true});
  }
  std::vector<VerifiedCase> verified;
  nlohmann::json summaries = nlohmann::json::array();
  int exit_code = kSuccess;
  for (std::size_t i = 0; i < files.size() && exit_code != kInterrupted; ++i) {
    const CommandContext context(case_options(arguments, files[i], several));
    const auto start = std::chrono::steady_clock::now();
    const VerifyReport report = verify_model(context, build_model(specs[i]));
    const std::string line = describe_verify(specs[i].name, report.outcome);
    if (!arguments.common.json) fmt::print("{}\n", line);
    context.finish("verify", report.summary);
    verified.push_back({specs[i].name, files[i], report.outcome, line,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    summaries.push_back(report.summary);
    exit_code = combined_exit_code(exit_code, report.exit_code);
  }
  if (!arguments.junit.empty()) write_junit(arguments.junit, verified);
  if (several && arguments.common.json) {
    bool all = true;
    for (const VerifiedCase& c : verified) all = all && c.result.agree;
    fmt::print("{}\n", nlohmann::json{{"cases", summaries}, {"agree", all && verified.size() == files.size()}}.dump(2));
  }
  return exit_code;
}

}  // namespace

void add_verify_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("verify", "compare the linear analysis with the run-up's whirl, per case");
  auto arguments = std::make_shared<VerifyArguments>();
  add_common_options(*command, arguments->common);
  command->add_option("MORE", arguments->more_cases, "further case files, verified one after the other");
  command->add_option("--junit", arguments->junit, "write a JUnit XML report (one test case per case) to FILE");
  command->callback([&action, arguments] { action = [arguments] { return run_verify(*arguments); }; });
}

}  // namespace whirl::cli
