// One bearing film alone: static equilibrium and the 8 stiffness and damping coefficients
// per journal speed under a static load along gravity.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct BearingRequest {
  std::string bearing;          // its name; empty: the first fluid-film bearing
  std::string film;             // of a floating ring: "inner" (also when empty) or "outer"
  std::vector<double> speeds_hz;  // > 0
  double load_n = 0.0;          // > 0
};

struct BearingPointValue {
  double speed_hz = 0.0, load_n = 0.0;
  std::string status;  // "converged", "eccentricity_limit" or "not_converged"
  std::string message;
  double eccentricity_ratio = 0.0, attitude_angle_deg = 0.0, sommerfeld_number = 0.0;
  double max_pressure_pa = 0.0, friction_torque_nm = 0.0;
  std::array<double, 4> stiffness{}, damping{};  // yy, yz, zy, zz; N/m and N s/m
};

class BearingSweep {
 public:
  struct Data;
  explicit BearingSweep(std::shared_ptr<const Data> data);
  const std::string& film_name() const;  // "BEARING" or "BEARING.inner|outer"
  const std::vector<BearingPointValue>& points() const;
  bool all_converged() const;
  std::string to_json(int indent = 2) const;  // `whirl bearing --json`
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;
};

// Throws InputError for an unknown bearing or film, speeds <= 0 or a load <= 0.
BearingSweep bearing(const Case& c, const BearingRequest& request);

}  // namespace whirl
