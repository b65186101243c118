// RunupOptions for tests: the defaults without the progress line on stderr.
#pragma once

#include "transient/runup.h"

namespace whirl::test {

inline RunupOptions quiet() {
  RunupOptions o;
  o.quiet = true;
  return o;
}

}  // namespace whirl::test
