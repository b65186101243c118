// The first word of a whirl command line, checked before CLI11 parses it: CLI11 answers an
// unknown command or a misplaced option with "A subcommand is required", naming neither.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace whirl::cli {

// The message for an unknown first word ("unknown command 'frobnicate'; expected one of
// check, bearing, ..."), or nothing when argv[1] is a command, --help, --version or absent.
std::optional<std::string> unknown_command_word(CLI::App& app, int argc, char** argv);

}  // namespace whirl::cli
