// Full-floating ring bearing: an inner film between the shaft journal and the ring bore and
// an outer film between the ring's outer surface and the fixed housing (paper Sec. 2.4,
// docs/design.md §4.3). Local positions: journal y, z, ring y, z; the ring also has a speed and
// an angle about +x. Loads (film loads are on each film's inner surface; its outer
// surface carries minus them):
//   on the shaft:    F_inner
//   on the ring:     -F_inner + F_outer
//   on the housing:  -F_outer
//   torque on ring:  T_outer-surface(inner film) + T_inner-surface(outer film)
#pragma once

#include "bearing/bearing.h"
#include "film/film_model.h"

namespace whirl {

class FloatingRingBearing final : public Bearing {
 public:
  // Throws std::invalid_argument for a negative ring mass or inertia, or a ring whose outer
  // radius (outer film's radius) does not exceed its bore (inner radius + inner clearance).
  FloatingRingBearing(std::string name, std::unique_ptr<FilmModel> inner,
                      std::unique_ptr<FilmModel> outer, double ring_mass,
                      double ring_polar_inertia);

  int num_positions() const override { return 4; }
  bool has_ring() const override { return true; }
  double ring_mass() const override { return ring_mass_; }
  double ring_polar_inertia() const override { return ring_polar_inertia_; }
  bool loads_depend_on_ring_angle() const override;
  std::vector<double> clearances() const override;  // inner, outer
  std::unique_ptr<BearingWorkspace> make_workspace() const override;
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace& ws) const override;

 private:
  BearingOutput tolerance_loads(const BearingOutput& loads) const override;

  std::unique_ptr<FilmModel> inner_, outer_;
  double ring_mass_, ring_polar_inertia_;
  std::string where_inner_, where_outer_;  // for FilmClosedError messages
};

}  // namespace whirl
