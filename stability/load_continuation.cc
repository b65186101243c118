// continue_in_load() (load_continuation.h).
#include "stability/load_continuation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace whirl {

LoadContinuation continue_in_load(const LoadLevelSolver& solve, const Eigen::VectorXd& start,
                                  const LoadContinuationOptions& o) {
  if (!(o.first_scale > 0.0 && o.first_scale <= 1.0) || !(o.growth > 1.0) || o.max_cuts < 0)
    throw std::invalid_argument(fmt::format(
        "load continuation: first_scale = {:g}, growth = {:g}, max_cuts = {}; expected "
        "0 < first_scale <= 1, growth > 1, max_cuts >= 0",
        o.first_scale, o.growth, o.max_cuts));
  LoadContinuation c;
  c.x = start;
  double scale = o.first_scale, growth = o.growth;
  for (int cuts = 0;;) {
    c.last = solve(scale, c.x);
    c.last_scale = scale;
    if (c.last.converged) {
      c.x = c.last.x;
      c.reached = scale;
      if (scale == 1.0) return c;
      scale = std::min(1.0, scale * growth);
      continue;
    }
    if (++cuts > o.max_cuts) {
      c.failure = fmt::format("load continuation stalled at {:.4g} of the load ({})", scale,
                              c.last.reason);
      return c;
    }
    if (c.reached == 0.0) {
      scale *= 0.5;
    } else {
      growth = std::sqrt(growth);
      scale = std::min(1.0, c.reached * growth);
    }
  }
}

}  // namespace whirl
