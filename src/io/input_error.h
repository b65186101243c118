// InputError (bad input: case file, --set override, command line; defined with the public
// API in whirl/errors.h) and the bound on input lists.
#pragma once

#include <whirl/errors.h>

namespace whirl {

// The longest list of values an input may ask for: the count of a case's [campbell].speeds
// range and the command line's number lists (--speeds FROM:TO:COUNT). Far more than any
// sweep needs, and small enough that a mistyped count ("50:2000:1000000000") is refused
// instead of exhausting the memory (docs/numerics.md, "List length bound").
inline constexpr int kMaxListLength = 100000;

}  // namespace whirl
