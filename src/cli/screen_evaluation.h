// One design point of `whirl screen`: the case read with the design's overrides, its Campbell
// sweep on one thread, and the stability margin drawn from it (design_margins,
// stability/screen_design.h).
#pragma once

#include <string>
#include <vector>

#include "stability/screen_design.h"

namespace whirl::cli {

// A design's own failure is reported in the result (kFailed, kInvalid), never thrown.
ScreenDesignResult evaluate_design(const std::string& case_file, const std::vector<std::string>& overrides);

}  // namespace whirl::cli
