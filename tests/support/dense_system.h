// A LinearSystem (stability/linear_system.h) from dense matrices, for the tests that write
// M, C and K of a small system by hand.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "stability/linear_system.h"

namespace whirl::test {

inline LinearSystem dense_system(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                 const Eigen::MatrixXd& stiffness,
                                 std::vector<std::pair<int, int>> lateral_pairs = {},
                                 double speed_hz = 0.0) {
  LinearSystem s;
  s.speed_hz = speed_hz;
  s.mass = mass.sparseView();
  s.damping = damping.sparseView();
  s.stiffness = stiffness.sparseView();
  s.lateral_pairs = std::move(lateral_pairs);
  return s;
}

}  // namespace whirl::test
