// Shared plumbing of the whirl commands.
#include "command_context.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "io/case_reader.h"
#include "output_check.h"

namespace whirl::cli {

void add_common_options(CLI::App& command, CommonOptions& options) {
  options.command = command.get_name();
  command.add_option("CASE", options.case_file, "case file (TOML)")->required();
  command.add_option("--out", options.out_dir, "directory for artifacts (CSV, JSON, plots)");
  command.add_flag("--json", options.json, "print the summary as one JSON document on stdout");
  command.add_option("--set", options.sets, "override a case value: KEY=VALUE (dotted path)")
      ->allow_extra_args(false);
  command.add_option("--threads", options.threads, "worker threads")
      ->check(CLI::Range(1, 1024));
  command.add_flag("--quiet", options.quiet, "no progress or notes on stderr (the stdout summary and error messages stay)");
}

CommandContext::CommandContext(const CommonOptions& options) : options_(options) {}

CaseSpec CommandContext::read_case() const {
  CaseSpec spec = whirl::read_case(options_.case_file, options_.sets);
  for (const auto& note : spec.notes) say("whirl: note: " + note);
  check_output_directory(options_.out_dir, output_files(options_.command));
  return spec;
}

const std::filesystem::path& CommandContext::out() const {
  if (out_.empty()) {
    out_ = options_.out_dir;
    std::filesystem::create_directories(out_);
  }
  return out_;
}

namespace {

// -0.0 (e.g. the frequency of a real eigenvalue, Im lambda / 2 pi of -0) written as 0.
void drop_negative_zeros(nlohmann::json& j) {
  if (j.is_number_float() && j.get<double>() == 0.0) j = 0.0;
  if (j.is_structured())
    for (auto& item : j) drop_negative_zeros(item);
}

}  // namespace

void CommandContext::finish(const std::string& name, const nlohmann::json& written) const {
  end_progress();
  nlohmann::json summary = written;
  drop_negative_zeros(summary);
  if (has_out()) {
    std::ofstream file(out() / (name + ".json"));
    file << summary.dump(2) << "\n";
  }
  if (options_.json) std::cout << summary.dump(2) << std::endl;
}

void CommandContext::progress(const std::string& line) const {
  if (options_.quiet) return;
  if (isatty(STDERR_FILENO)) {
    fmt::print(stderr, "\r\033[K{}", line);
    progress_open_ = true;
    return;
  }
  // Logs get a line every 10 s at most, not one per step.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < std::chrono::seconds(10)) return;
  last_progress_ = now;
  fmt::print(stderr, "{}\n", line);
}

void CommandContext::end_progress() const {
  if (progress_open_) fmt::print(stderr, "\n");
  progress_open_ = false;
}

void CommandContext::say(const std::string& line) const {
  if (!options_.quiet) warn(line);
}

void CommandContext::warn(const std::string& line) const {
  end_progress();
  fmt::print(stderr, "{}\n", line);
}

void warn_near_contact(const CommandContext& context, const std::vector<std::string>& films) {
  for (size_t i = 0; i < films.size() && i < 3; ++i)
    context.say("whirl: warning: linearized at the contact limit, outside the film model's "
                "validity: " + films[i]);
  if (films.size() > 3) context.say(fmt::format("whirl: warning: ... and {} more films at the contact limit", films.size() - 3));
}

}  // namespace whirl::cli
