// A small valid case file as text, and the reader's problems with a text, for the case
// reader's tests (their error tests quote line numbers of this text).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/case_reader.h"
#include "io/input_error.h"

namespace whirl::test {

// A journal node and a disk node joined by a spring; one journal bearing with a short film.
inline const std::string kSmallCase = R"([rotor]
[[rotor.nodes]]
name = "journal"
x = 0.0
mass = 0.5
[[rotor.nodes]]
name = "disk"
x = 0.1
mass = 2.5
[[rotor.springs]]
between = ["journal", "disk"]
stiffness = "3e6 N/m"
[[bearings]]
name = "left"
at = "journal"
type = "journal"
[bearings.film]
radius = "9 mm"
length = "10 mm"
clearance = "32 um"
viscosity = "6.4 mPa s"
)";

// The problems the reader reports for the text (read as "case.toml"); a test failure when it
// accepts the text.
inline std::vector<std::string> problems_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read_case_string(text, "case.toml", overrides);
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

}  // namespace whirl::test
