// Ctrl-C and SIGTERM ask long work to stop cleanly and keep what it computed. Only the
// commands that poll the flag (runup, verify, screen) install the handlers, as their first
// step, so that a signal during the case reading or the start equilibrium is kept until the
// run-up polls it; the others keep the default action and simply end.
#pragma once

#include <atomic>

namespace whirl::cli {

void install_stop_handlers();
std::atomic<bool>& stop_requested();

}  // namespace whirl::cli
