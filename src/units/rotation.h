// Conversion between angular velocity (rad/s, used inside the code) and rotational speed
// (Hz = rev/s, used in case files and outputs; docs/design.md §2).
#pragma once

#include <numbers>

namespace whirl {

// Hz per rad/s: one revolution is 2 pi rad.
inline constexpr double kHzPerRad = 0.5 / std::numbers::pi;

}  // namespace whirl
