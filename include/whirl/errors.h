// The errors of whirl's public API: bad input (InputError, every problem found, each
// "<file>:<line>:<col>: <key> = <value>; expected <constraint>") and numerical trouble
// (NumericalError: what failed and where, e.g. the speed or the run-up time).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace whirl {

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems)
      : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
  explicit InputError(const std::string& problem) : InputError(std::vector<std::string>{problem}) {}

  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& problems) {
    std::string text;
    for (const auto& p : problems) {
      if (!text.empty()) text += '\n';
      text += p;
    }
    return text;
  }

  std::vector<std::string> problems_;
};

// what() is the solver's message (as the CLI prints it); where() the analysis it ended.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& what, std::string where)
      : std::runtime_error(what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace whirl
