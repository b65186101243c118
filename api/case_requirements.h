// What a command needs of a case beyond what the reader validates: the [runup] table of
// runup and verify, the [campbell] speeds of campbell, verify and screen. Checked right
// after reading, so that a missing table ends with exit 2 before any long computation.
#pragma once

#include <string>

#include "io/case_spec.h"

namespace whirl {

struct CaseNeeds {
  bool runup = false;            // a [runup] table
  bool campbell_speeds = false;  // [campbell].speeds (unless the command's --speeds gives them)
};

// Throws InputError "<file>: missing table [runup]; expected ..." naming each missing part.
void require_case_parts(const CaseSpec& spec, const std::string& command, CaseNeeds needs);

}  // namespace whirl
