// whirl's C++ API: read a case, then run its analyses (campbell, bearing, modes, runup,
// verify, screen, cycles); every result gives the JSON of the
// matching CLI command (to_json). Errors: InputError and NumericalError (whirl/errors.h).
#pragma once

#include <string>

#include "whirl/bearing.h"
#include "whirl/campbell.h"
#include "whirl/case.h"
#include "whirl/cycles.h"
#include "whirl/errors.h"
#include "whirl/modes.h"
#include "whirl/runup.h"
#include "whirl/screen.h"
#include "whirl/verify.h"

namespace whirl {

std::string version();  // e.g. "0.1.0"

}  // namespace whirl
