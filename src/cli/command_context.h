// What every whirl command shares: the common options, the case it reads, where its
// artifacts go, its JSON summary and its progress line on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "io/case_spec.h"

namespace whirl::cli {

// The exit codes of docs/design.md §5; besides, 4 for an exception no other code covers (a bug) and
// 130 (128 + SIGINT, as shells report it) when SIGINT/SIGTERM stopped the work, results kept.
enum ExitCode : int {
  kSuccess = 0,
  kVerifyFailed = 1,
  kBadInput = 2,
  kNumericalFailure = 3,
  kInternalError = 4,
  kInterrupted = 130,
};

// A numerical failure that ends a command with exit code 3 (after its results are written).
struct NumericalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommonOptions {
  std::string case_file;
  std::string out_dir;  // empty: no artifacts
  bool json = false;
  std::vector<std::string> sets;
  int threads = 1;
  bool quiet = false;
  std::string command;  // the subcommand's name: which files --out must be able to take
};

// Adds --out, --json, --set, --threads, --quiet and the CASE positional to a subcommand.
void add_common_options(CLI::App& command, CommonOptions& options);

class CommandContext {
 public:
  explicit CommandContext(const CommonOptions& options);
  const CommonOptions& options() const { return options_; }
  // Reads and validates the case with the --set overrides, then checks that --out can take
  // the command's files (output_check.h); throws InputError.
  CaseSpec read_case() const;
  bool has_out() const { return !options_.out_dir.empty(); }
  // The --out directory, created on first use.
  const std::filesystem::path& out() const;
  // Writes NAME.json under --out (if any) and prints the summary on stdout with --json.
  void finish(const std::string& name, const nlohmann::json& summary) const;
  // A line of progress on stderr, unless --quiet (rewritten in place on a terminal).
  void progress(const std::string& line) const;
  void end_progress() const;
  // A message on stderr, unless --quiet.
  void say(const std::string& line) const;
  // A message on stderr even with --quiet: why a run fails (a speed, design or cycle that
  // failed), which --quiet must never hide.
  void warn(const std::string& line) const;

 private:
  CommonOptions options_;
  mutable std::filesystem::path out_;
  mutable bool progress_open_ = false;
  mutable std::chrono::steady_clock::time_point last_progress_{};
};

// "whirl: warning:" lines on stderr (unless --quiet) for films linearized at the contact limit
// (LinearSystem::near_contact): at most 3, then how many more.
void warn_near_contact(const CommandContext& context, const std::vector<std::string>& films);

}  // namespace whirl::cli
