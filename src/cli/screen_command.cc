// whirl screen CASE: the stability margin of every design of a grid of lobe shapes and case
// values, in parallel (threads, MPI ranks), resumable, ranked, with tables and maps
// (docs/design.md §4.10, docs/screening.md).
#include <fmt/format.h>

#include <chrono>
#include <optional>

#include "api/case_requirements.h"
#include "command_context.h"
#include "commands.h"
#include "screen_designs.h"
#include "screen_json.h"
#include "screen_lock.h"
#include "screen_output.h"
#include "screen_runner.h"
#include "stop_signal.h"
#include "verify_output.h"

namespace whirl::cli {
namespace {

constexpr int kPlottedDesigns = 4;  // damping curves besides the baseline
constexpr int kShownDesigns = 10;   // rows of the terminal table

struct ScreenOptions {
  CommonOptions common;
  ScreenGridOptions grid;
  int verify_top = 0;
};

// The --set list of a design: the command's own, then the design's.
std::vector<std::string> design_sets(const CommonOptions& common, const std::vector<std::string>& design) {
  std::vector<std::string> sets = common.sets;
  sets.insert(sets.end(), design.begin(), design.end());
  return sets;
}

// Overrides that make every design invalid (a misspelt --sweep key, an --amplitudes value
// out of range) are bad input of the command, refused before any design runs. The designs
// are read and built (cheap: no equilibrium) in order until one is valid, so a screen whose
// first design is valid pays for one read.
void refuse_if_every_design_invalid(const ScreenOptions& o, const ScreenGrid& grid) {
  std::string first;
  for (std::size_t d = 0; d < grid.size(); ++d) {
    try {
      build_design(o.common.case_file, design_sets(o.common, grid.overrides(d)));
      return;
    } catch (const InputError& e) {
      if (first.empty()) first = e.what();
    }
  }
  if (grid.size() == 0) return;
  throw InputError(fmt::format("whirl screen: all {} designs are invalid, nothing screened; design #0 ({}): {}",
                               grid.size(), describe_values(grid, grid.values(0)), first));
}

// The verify comparison of the `count` best designs, each under OUT/verify_top/design_N.
// Returns the entries of verify_top[] and raises exit_code to 1 (disagree) or 3 (failure).
nlohmann::json verify_best(const CommandContext& context, const ScreenTable& table, int count, int& exit_code) {
  nlohmann::json entries = nlohmann::json::array();
  for (size_t r = 0; r < table.ranking.size() && static_cast<int>(entries.size()) < count; ++r) {
    const ScreenDesign& d = table.designs[table.ranking[r]];
    if (d.result.status != DesignStatus::kOk || stop_requested().load()) break;
    const std::size_t index = d.index;
    const nlohmann::json values = table.grid.values(index);
    CommonOptions options = context.options();
    options.sets = d.overrides;
    options.json = false;
    options.command = "verify";  // the files --out must take (output_check.h)
    options.out_dir = context.has_out() ? (context.out() / "verify_top" / fmt::format("design_{}", index)).string() : "";
    const CommandContext design_context(options);
    nlohmann::json entry = {{"index", index}, {"rank", r + 1}, {"values", values}};
    context.say(fmt::format("whirl screen: verify design #{} ({})", index, describe_values(table.grid, values)));
    int code = kNumericalFailure;
    try {
      const VerifyReport report = verify_model(design_context, build_model(design_context.read_case()));
      design_context.finish("verify", report.summary);
      for (const char* key : {"linear_onset_speed_hz", "runup_onset_speed_hz", "linear_frequency_hz",
                              "runup_frequency_hz", "relative_difference", "tolerance", "agree"})
        entry[key] = report.summary[key];
      code = report.exit_code;
      context.say(describe_verify(fmt::format("design #{}", index), report.outcome));
    } catch (const std::exception& e) {
      entry["message"] = e.what();
      context.warn(fmt::format("whirl screen: verify design #{}: {}", index, e.what()));
    }
    entry["exit_code"] = code;
    if (code == kNumericalFailure || (code == kVerifyFailed && exit_code != kNumericalFailure)) exit_code = code;
    entries.push_back(std::move(entry));
  }
  return entries;
}

// The circular baseline of the best design: from the grid if it holds it, else computed
// (only after a complete screen).
std::optional<ScreenBaseline> circular_baseline(const ScreenOptions& o, const ScreenGrid& grid,
                                                const ScreenTable& table, bool complete,
                                                const CommandContext& context) {
  if (table.ranking.empty()) return std::nullopt;
  const std::vector<std::string> circular = grid.circular_overrides(table.designs[table.ranking.front()].index);
  if (circular.empty()) return std::nullopt;
  const std::vector<std::string> sets = design_sets(o.common, circular);
  const std::string key = design_key(sets);
  const ScreenDesign* in_grid = nullptr;  // the last design with these overrides
  for (const ScreenDesign& d : table.designs)
    if (design_key(d.overrides) == key) in_grid = &d;
  if (in_grid) return ScreenBaseline{*in_grid, true};
  if (!complete) return std::nullopt;
  context.say("whirl screen: circular baseline");
  return ScreenBaseline{ScreenDesign{0, sets, evaluate_design(o.common.case_file, sets)}, false};
}

// Reads the journal: fills `finished` with the designs of an earlier run (same overrides) and
// returns the others, to be computed.
std::vector<std::size_t> resume(const ScreenOptions& o, const ScreenGrid& grid, const CommandContext& context,
                                const ScreenJournal& journal, std::vector<std::optional<ScreenDesign>>& finished) {
  int unreadable = 0;
  const std::map<std::string, ScreenDesign> earlier = journal.load(unreadable);
  if (unreadable > 0)
    context.say(fmt::format("whirl screen: {} unreadable line(s) in {} ignored (cut by an interruption?)",
                            unreadable, journal.path().string()));
  std::vector<std::size_t> pending;
  for (std::size_t d = 0; d < grid.size(); ++d) {
    const auto found = earlier.find(design_key(design_sets(o.common, grid.overrides(d))));
    if (found == earlier.end()) {
      pending.push_back(d);
      continue;
    }
    finished[d] = found->second;
    finished[d]->index = d;
  }
  return pending;
}

struct ScreenCounts {
  std::size_t computed = 0, skipped = 0, failed = 0, invalid = 0;
};

// The summary of docs/design.md §5 but for processes, threads and wall_time_s.
nlohmann::json screen_summary(const std::string& case_name, const ScreenTable& table, const ScreenCounts& counts,
                              bool interrupted, const nlohmann::json& verified) {
  const ScreenGrid& grid = table.grid;
  nlohmann::json dimensions = nlohmann::json::array();
  for (const ScreenDimension& d : grid.dimensions())
    dimensions.push_back({{"name", d.name}, {"keys", d.keys}, {"values", d.shown}});
  nlohmann::json ranking = nlohmann::json::array();
  for (std::size_t p : table.ranking) ranking.push_back(table.designs[p].index);
  return {{"case", case_name},
          {"dimensions", dimensions},
          {"designs", screen_designs_json(table)},
          {"ranking", ranking},
          {"best", ranking.empty() ? nlohmann::json(nullptr) : ranking.front()},
          {"baseline", screen_baseline_json(table)},
          {"total", grid.size()},
          {"computed", counts.computed},
          {"skipped", counts.skipped},
          {"failed", counts.failed},
          {"invalid", counts.invalid},
          {"remaining", grid.size() - table.designs.size()},
          {"interrupted", interrupted},
          {"verify_top", verified}};
}

// How a screen ran: complete or interrupted, on how many processes, since when.
struct ScreenRun {
  bool complete;
  int processes;
  std::chrono::steady_clock::time_point start;
};

// Writes the screen's summary (JSON, CSV, figures, the text table) and returns the exit
// code: interrupted, else verify's code of the best designs, else whether all designs failed.
int report_screen(const ScreenOptions& o, const CommandContext& context, const std::string& case_name,
                  const ScreenTable& table, ScreenCounts counts, const ScreenRun& run,
                  const nlohmann::json& verified, int verify_code) {
  for (const ScreenDesign& d : table.designs) {
    counts.failed += d.result.status == DesignStatus::kFailed;
    counts.invalid += d.result.status == DesignStatus::kInvalid;
  }
  nlohmann::json summary = screen_summary(case_name, table, counts, !run.complete, verified);
  summary["processes"] = run.processes;
  summary["threads"] = o.common.threads;
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
  if (context.has_out()) {
    write_screen_csv(context.out(), table);
    write_screen_map(context.out(), table, case_name);
    write_screen_damping(context.out(), table, case_name, kPlottedDesigns);
  }
  const std::size_t total = table.grid.size();
  if (!o.common.json)
    fmt::print("{}: {} of {} designs (computed {}, done before {}, failed {}, invalid {}){}\n{}", case_name,
               table.designs.size(), total, counts.computed, counts.skipped, counts.failed, counts.invalid,
               run.complete ? "" : " - interrupted, rerun the same command to resume",
               describe_screen(table, kShownDesigns));
  context.finish("screen", summary);
  if (!run.complete) return kInterrupted;  // as an interrupted run-up
  if (verify_code != kSuccess) return verify_code;
  if (counts.failed + counts.invalid < table.designs.size()) return kSuccess;
  // Every design failed: the run fails, and --quiet must not hide why.
  if (!table.designs.empty())
    context.warn(fmt::format("whirl screen: every design failed; design #{}: {}", table.designs.front().index,
                             table.designs.front().result.message));
  return kNumericalFailure;
}

int run_screen(const ScreenOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  install_stop_handlers();  // Ctrl-C: finish the designs in flight, keep the journal
  // Every rank reads the case and builds the same grid; bad input ends them all alike.
  const CaseSpec base = CommandContext(o.common).read_case();
  require_case_parts(base, "screen", {.runup = o.verify_top > 0, .campbell_speeds = true});
  const ScreenGrid grid(base, o.grid);
  refuse_if_every_design_invalid(o, grid);
  const auto task = [&](std::size_t d) {
    return evaluate_design(o.common.case_file, design_sets(o.common, grid.overrides(d)));
  };
  ScreenProcesses processes;
  if (!processes.root()) {
    processes.run({}, 1, task, {});
    return kSuccess;
  }
  const CommandContext context(o.common);
  ScreenLock lock;
  if (context.has_out() && !lock.acquire(context.out(), [&](const std::string& s) { context.say(s); })) {
    processes.run({}, 1, task, {});  // release the other ranks
    context.say("whirl screen: interrupted while waiting for the other screen; nothing computed");
    return 130;
  }

  // Resume: the designs of an earlier run with the same overrides are not computed again.
  std::vector<std::optional<ScreenDesign>> finished(grid.size());
  std::vector<std::size_t> pending;
  std::optional<ScreenJournal> journal;
  try {
    journal.emplace(context.has_out() ? context.out() / "screen_designs.jsonl" : std::filesystem::path());
    pending = resume(o, grid, context, *journal, finished);
  } catch (...) {
    processes.run({}, 1, task, {});  // the other ranks must not wait for designs
    throw;
  }
  const std::size_t skipped = grid.size() - pending.size();
  context.say(fmt::format("whirl screen {}: {} designs{}{}", base.name, grid.size(),
                          skipped ? fmt::format(", {} done before", skipped) : "",
                          processes.size() > 1 ? fmt::format(", {} MPI ranks", processes.size()) : ""));

  std::size_t computed = 0, failures = 0;
  const auto sink = [&](std::size_t d, ScreenDesignResult result) {
    ScreenDesign design{d, design_sets(o.common, grid.overrides(d)), std::move(result)};
    journal->append(design_line(grid, design));
    ++computed;
    if (design.result.status != DesignStatus::kOk) {
      ++failures;
      context.say(fmt::format("whirl screen: design #{} ({}) {}: {}", d, describe_values(grid, grid.values(d)),
                              to_string(design.result.status), design.result.message));
    }
    finished[d] = std::move(design);
    context.progress(fmt::format("screen: {}/{} designs ({} failed)", skipped + computed, grid.size(), failures));
  };
  const bool complete = processes.run(pending, o.common.threads, task, sink);
  context.end_progress();

  ScreenTable table{grid, {}, {}, std::nullopt};
  for (auto& design : finished)
    if (design) table.designs.push_back(std::move(*design));
  table.ranking = rank_designs(table.designs);
  table.baseline = circular_baseline(o, grid, table, complete, context);

  int exit_code = kSuccess;
  nlohmann::json verified = nlohmann::json::array();
  if (complete && o.verify_top > 0) verified = verify_best(context, table, o.verify_top, exit_code);

  ScreenCounts counts{computed, skipped, 0, 0};
  const ScreenRun run{complete, processes.size(), start};
  return report_screen(o, context, base.name, table, counts, run, verified, exit_code);
}

}  // namespace

void add_screen_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "screen", "stability margin over lobe shapes and case values, in parallel and resumable");
  auto o = std::make_shared<ScreenOptions>();
  add_common_options(*command, o->common);
  command->add_option("--lobes", o->grid.lobes, "lobe counts: a,b,c or FROM:TO:COUNT");
  command->add_option("--amplitudes", o->grid.amplitudes,
                      "profile amplitudes (delta c / c_nominal; 0 = circular): a,b,c or FROM:TO:COUNT");
  command->add_option("--phases", o->grid.phases, "profile phases in degrees: a,b,c or FROM:TO:COUNT");
  command->add_option("--film", o->grid.film,
                      "films the profile goes to: all, BEARING, BEARING.inner or BEARING.outer (default all)");
  command->add_option("--sweep", o->grid.sweeps,
                      "sweep case values: KEY=LIST or KEY1,KEY2=LIST (the same value to each key)")
      ->allow_extra_args(false);
  command->add_option("--verify-top", o->verify_top, "run verify (Campbell vs run-up) on the N best designs")
      ->check(CLI::NonNegativeNumber);
  command->callback([&action, o] { action = [o] { return run_screen(*o); }; });
}

}  // namespace whirl::cli
