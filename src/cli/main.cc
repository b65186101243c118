// whirl: the command-line front end. Maps every failure to the exit codes of docs/design.md §5:
// 0 success, 1 verification failed, 2 bad input, 3 numerical failure (4 internal error, 130
// interrupted: ExitCode in command_context.h).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "command_context.h"
#include "command_word.h"
#include "commands.h"
#include "film/film_model.h"
#include "film/reynolds_film.h"
#include "io/case_reader.h"
#include "stability/operating_point.h"
#include "transient/steady_state_linearizer.h"

namespace {

int numerical_failure(const std::exception& e) {
  fmt::print(stderr, "whirl: numerical failure: {}\n", e.what());
  return whirl::cli::kNumericalFailure;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace whirl::cli;
  CLI::App app{
      "whirl: linear stability, Campbell diagrams and nonlinear run-ups of rotors in "
      "hydrodynamic journal bearings"};
#ifdef WHIRL_WITH_MPI
  app.set_version_flag("--version", std::string(WHIRL_VERSION) + " (mpi)");  // tests look for "mpi"
#else
  app.set_version_flag("--version", std::string(WHIRL_VERSION));
#endif
  app.require_subcommand(1);
  CommandAction action;
  add_check_command(app, action);
  add_bearing_command(app, action);
  add_modes_command(app, action);
  add_campbell_command(app, action);
  add_runup_command(app, action);
  add_verify_command(app, action);
  add_screen_command(app, action);
  add_cycles_command(app, action);
  if (const auto unknown = unknown_command_word(app, argc, argv)) {
    fmt::print(stderr, "{}\n", *unknown);
    return kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kSuccess : kBadInput;
  }
  try {
    return action();
  } catch (const whirl::InputError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kBadInput;
  } catch (const whirl::FilmClosedError& e) {
    return numerical_failure(e);
  } catch (const whirl::EquilibriumError& e) {
    return numerical_failure(e);
  } catch (const whirl::ReynoldsConvergenceError& e) {
    return numerical_failure(e);
  } catch (const whirl::SteadyStateError& e) {
    return numerical_failure(e);
  } catch (const whirl::NumericalError& e) {
    // The analysis it ended first, e.g. "whirl: numerical failure in bearing left equilibrium: ...".
    fmt::print(stderr, "whirl: numerical failure in {}: {}\n", e.where(), e.what());
    return kNumericalFailure;
  } catch (const NumericalFailure& e) {
    return numerical_failure(e);
  } catch (const std::invalid_argument& e) {
    // Builders reject combinations the reader cannot see alone (e.g. a film model that does
    // not support the chosen cavitation model).
    fmt::print(stderr, "whirl: bad input: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "whirl: internal error: {}\n", e.what());
    return kInternalError;
  }
}
