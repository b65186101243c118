// Linear bearing: F = -K(Omega) q - C(Omega) q' on the journal (docs/design.md §2), with
// K(Omega) = K_0(f) + Omega K_speed and C(Omega) = C_0(f) + Omega C_speed, f = Omega / 2 pi.
// K_0, C_0 are the constant matrices, or, where a table over speed is given, its linear
// interpolation (constant beyond the table's ends); a table replaces its constant matrix.
#pragma once

#include "bearing/bearing.h"

namespace whirl {

class LinearBearing final : public Bearing {
 public:
  // Throws std::invalid_argument naming the bearing and the table entry that is invalid.
  LinearBearing(std::string name, const LinearBearingSpec& spec);

  struct Matrices {
    Eigen::Matrix2d stiffness, damping;  // at the speed
  };
  Matrices matrices(double shaft_speed) const;

  int num_positions() const override { return 2; }
  bool has_ring() const override { return false; }
  std::vector<double> clearances() const override { return {}; }  // no film
  std::unique_ptr<BearingWorkspace> make_workspace() const override;
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace& ws) const override;
  // Exact: K and C at the shaft speed.
  BearingCoefficients coefficients(const BearingInput& in, BearingWorkspace& ws,
                                   Differences differences = Differences::kCentral) const override;

 private:
  LinearBearingSpec spec_;
};

}  // namespace whirl
