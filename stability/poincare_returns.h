// Poincaré returns of a sampled motion and the test that tells a quasi-periodic motion (two
// incommensurate frequencies, a torus) from a periodic one the shooting could not close
// (docs/numerics.md, "Periodic orbits by shooting"). The section is the maxima of one
// coordinate q: downward zero crossings of its rate v.
#pragma once

#include <string>
#include <vector>

namespace whirl {

struct PoincareReturns {
  std::vector<double> times, positions;  // of each return, by linear interpolation
  int last_sample = -1;                  // the sample just before the last return
};

// q and v sampled at equal spacing dt (same length).
PoincareReturns poincare_returns(const std::vector<double>& q, const std::vector<double>& v, double dt);

struct QuasiPeriodicCriteria {
  int min_returns = 8;  // fewer returns tell nothing
  // The returns' range, as a fraction of the motion's amplitude, below which the motion is
  // periodic (a fixed point of the return map).
  double min_spread = 0.02;
  // Returns closer than this fraction of their range are one value (one point of a
  // period-k orbit, visited every k returns).
  double cluster_tolerance = 0.01;
  // A transient settling onto a cycle has shrinking steps between returns: the later half's
  // mean step below this fraction of the earlier half's is a settling motion.
  double min_step_ratio = 0.5;
};

struct ReturnsVerdict {
  bool quasi_periodic = false;
  double spread = 0.0;      // range of the returns / amplitude
  int distinct_values = 0;  // clusters of the returns
  double step_ratio = 0.0;  // later half's mean |step| / earlier half's
  std::string evidence;     // the above in words
};

// Quasi-periodic: enough returns, spread over more than min_spread of the amplitude, in
// more distinct values than half their count (no period-k orbit), and not settling.
ReturnsVerdict classify_returns(const std::vector<double>& positions, double amplitude,
                                const QuasiPeriodicCriteria& criteria = {});

}  // namespace whirl
