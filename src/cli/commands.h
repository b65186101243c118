// The whirl subcommands. Each add_*_command registers its options on the app and, when
// chosen, stores the action that main() runs inside the error-to-exit-code mapping.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace whirl::cli {

using CommandAction = std::function<int()>;

void add_check_command(CLI::App& app, CommandAction& action);
void add_bearing_command(CLI::App& app, CommandAction& action);
void add_modes_command(CLI::App& app, CommandAction& action);
void add_campbell_command(CLI::App& app, CommandAction& action);
void add_runup_command(CLI::App& app, CommandAction& action);
void add_verify_command(CLI::App& app, CommandAction& action);
void add_screen_command(CLI::App& app, CommandAction& action);
void add_cycles_command(CLI::App& app, CommandAction& action);

}  // namespace whirl::cli
