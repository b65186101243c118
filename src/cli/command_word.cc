// Names an unknown command word or a top-level option whirl does not have.
#include "command_word.h"

#include <fmt/format.h>

namespace whirl::cli {

std::optional<std::string> unknown_command_word(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return std::nullopt;
  const std::string word = argv[1];
  std::string names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == word) return std::nullopt;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  if (word == "--help" || word == "-h" || word == "--version") return std::nullopt;
  if (word.starts_with("-"))
    return fmt::format("whirl: unknown option '{}'; expected a command first, one of {} (whirl --help)",
                       word, names);
  return fmt::format("whirl: unknown command '{}'; expected one of {} (whirl --help)", word, names);
}

}  // namespace whirl::cli
