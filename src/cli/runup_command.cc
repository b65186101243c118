// whirl runup CASE: a nonlinear run-up integrated with SUNDIALS, its spectrogram, whirl
// onsets, orbits and histories.
#include <fmt/format.h>

#include "model/speed_profile.h"
#include "api/case_requirements.h"
#include "command_context.h"
#include "commands.h"
#include "io/input_error.h"
#include "list_option.h"
#include "runup_execution.h"
#include "runup_output.h"
#include "stop_signal.h"

namespace whirl::cli {
namespace {

struct RunupCommandOptions {
  CommonOptions common;
  std::string orbits;  // speeds (Hz) of the orbit plots; empty: 1/3 and 2/3 of the speeds reached
  int revolutions = 10;
};

// --orbits within the run's speeds: an orbit "at 100 Hz" of a run from 150 Hz would be drawn
// at the start, mislabelled.
void check_orbit_speeds(const RunupCommandOptions& o, const std::vector<double>& orbits, const CaseSpec& spec) {
  const auto [lo, hi] = SpeedProfile(spec.runup).reached_speeds_hz(spec.runup.duration);
  for (double s : orbits)
    if (s < lo || s > hi)
      throw InputError(fmt::format("--orbits = '{}'; expected speeds within the run's range {} to {} Hz "
                                   "([runup] of {}), found {} Hz", o.orbits, lo, hi, spec.file, s));
}

int run_runup_command(const RunupCommandOptions& o) {
  install_stop_handlers();  // before anything: a signal during the start keeps what exists
  const CommandContext context(o.common);
  const CaseSpec spec = context.read_case();
  require_case_parts(spec, "runup", {.runup = true});
  const std::vector<double> orbits = parse_orbit_speeds(o.orbits);
  check_orbit_speeds(o, orbits, spec);
  const Model model = build_model(spec);
  const RunupExecution run = execute_runup(context, model);

  nlohmann::json summary = runup_json(run.result, run.analysis ? &*run.analysis : nullptr);
  summary["case"] = spec.name;
  if (!o.common.json) {
    fmt::print("{}: run-up {} at t = {:.4g} s, {} steps in {:.3g} s wall\n", spec.name,
               to_string(run.result.status), run.result.end_time, run.result.statistics.steps,
               run.result.wall_time_s);
    if (run.analysis) {
      if (run.analysis->events.empty()) fmt::print("no subsynchronous whirl in {}\n", run.analysis->channel);
      for (const WhirlEvent& e : run.analysis->events)
        fmt::print("  {:<16} at {:.5g} Hz shaft speed (t = {:.4g} s): {:.5g} Hz, amplitude {:.3g}\n",
                   to_string(e.kind), e.speed_hz, e.time_s, e.frequency_hz, e.amplitude);
    }
  }
  if (context.has_out()) {
    const std::vector<double> orbit_speeds = o.orbits.empty() ? default_orbit_speeds(run.result) : orbits;
    if (run.analysis) write_spectrogram(context, run.result, *run.analysis, spec.name + ": run-up spectrogram");
    write_orbits_and_histories(context, model, run.result, orbit_speeds, o.revolutions, spec.name);
  }
  context.finish("runup", summary);
  return runup_exit_code(run.result);
}

}  // namespace

void add_runup_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("runup", "nonlinear run-up with spectrogram and whirl onsets");
  auto o = std::make_shared<RunupCommandOptions>();
  add_common_options(*command, o->common);
  command->add_option("--orbits", o->orbits, "shaft speeds (Hz) of the orbit plots: a,b or FROM:TO:COUNT");
  command->add_option("--revolutions", o->revolutions, "shaft revolutions per orbit")
      ->check(CLI::Range(1, 10000));
  command->callback([&action, o] { action = [o] { return run_runup_command(*o); }; });
}

}  // namespace whirl::cli
