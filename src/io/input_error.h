// InputError: bad input (case file, --set override, command line), with every problem found.
// Each problem reads "<file>:<line>:<col>: <key> = <value>; expected <constraint>".
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace whirl {

// The longest list of values an input may ask for: the count of a case's [campbell].speeds
// range and the command line's number lists (--speeds FROM:TO:COUNT). Far more than any
// sweep needs, and small enough that a mistyped count ("50:2000:1000000000") is refused
// instead of exhausting the memory (docs/numerics.md, "List length bound").
inline constexpr int kMaxListLength = 100000;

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

}  // namespace whirl
