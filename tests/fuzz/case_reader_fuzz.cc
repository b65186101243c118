// libFuzzer target for the case reader (docs/design.md §3): any bytes given as a case file
// must either read into a CaseSpec or end in InputError. Any other exception, a crash or a
// sanitizer report is a bug. Build with -DWHIRL_FUZZ=ON and clang (README, "Reliability").
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/case_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)whirl::read_case_string(text, "fuzz.toml");
  } catch (const whirl::InputError&) {
    // Bad input, reported as the contract says.
  }
  return 0;
}
