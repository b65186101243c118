// The JSON form of a screen's designs, written and read only at the edges: the lines of
// screen_designs.jsonl (the journal a rerun resumes from), the MPI messages between ranks,
// and the designs[] of the summary.
#pragma once

#include <nlohmann/json.hpp>

#include "screen_designs.h"
#include "api/internal.h"
#include "stability/screen_design.h"

namespace whirl::cli {

// design_result_json (api/internal.h) writes a result.

// The inverse of design_result_json (keys it does not know are ignored).
ScreenDesignResult design_result_from_json(const nlohmann::json& object);

// One journal line: {"index", "values", "overrides", ...result}; values from the grid.
nlohmann::json design_line(const ScreenGrid& grid, const ScreenDesign& design);

}  // namespace whirl::cli
