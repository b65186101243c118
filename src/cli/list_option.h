// Lists of numbers on the command line: "100,200,400" or a range "FROM:TO:COUNT".
#pragma once

#include <string>
#include <vector>

#include "io/input_error.h"

namespace whirl::cli {

// The longest list an option may give is whirl::kMaxListLength (io/input_error.h), the
// case reader's bound too.

// Throws InputError naming the option and the text when it is neither form, a value is not
// finite, or the list is longer than kMaxListLength.
std::vector<double> parse_number_list(const std::string& option, const std::string& text);

// As parse_number_list for shaft speeds in Hz, which must also be > 0 (the case file's rule
// for [campbell].speeds: fluid films carry no load at standstill) and increasing.
std::vector<double> parse_speed_list(const std::string& option, const std::string& text);

// The --orbits speeds (Hz, > 0, any order); empty for an empty text (the default speeds).
std::vector<double> parse_orbit_speeds(const std::string& text);

// Throws InputError naming the option unless value is finite and > 0 (a single speed).
void check_speed(const std::string& option, double value_hz);

}  // namespace whirl::cli
