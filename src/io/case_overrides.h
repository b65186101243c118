// --set overrides (private to src/io): "KEY=VALUE" applied to the parsed case tree before
// it is read, so that every check and message applies to set values as to written ones.
#pragma once

#include <toml++/toml.h>

#include <string>

#include "io/case_check.h"

namespace whirl::case_io {

// Applies one "KEY=VALUE" to the tree; problems name the argument ("--set KEY=VALUE").
void apply_override(toml::table& root, const std::string& argument, Context& ctx);

}  // namespace whirl::case_io
