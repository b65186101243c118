// libFuzzer target for the case reader (docs/design.md §3): any bytes given as a case file
// must either read into a CaseSpec or end in InputError. Any other exception, a crash or a
// sanitizer report is a bug. Input: the case text, then optionally a NUL byte and --set
// overrides, one per line (so that the override parser is fuzzed too). Build with
// -DWHIRL_FUZZ=ON and clang (README, "Reliability").
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string text = input.substr(0, nul);
  std::vector<std::string> overrides;
  if (nul != std::string::npos) {
    std::stringstream lines(input.substr(nul + 1));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
  }
  try {
    (void)whirl::read_case_string(text, "fuzz.toml", overrides);
  } catch (const whirl::InputError&) {
    // Bad input, reported as the contract says.
  }
  return 0;
}
