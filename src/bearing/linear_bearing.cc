// Linear bearing with speed-dependent coefficient tables.
#include "bearing/linear_bearing.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace whirl {
namespace {

// A piecewise-linear table at f, constant beyond its ends.
Eigen::Matrix2d interpolate(const std::vector<double>& speeds_hz,
                            const std::vector<Eigen::Matrix2d>& table, double f) {
  if (f <= speeds_hz.front()) return table.front();
  if (f >= speeds_hz.back()) return table.back();
  const std::size_t hi =
      std::upper_bound(speeds_hz.begin(), speeds_hz.end(), f) - speeds_hz.begin();
  const std::size_t lo = hi - 1;
  const double w = (f - speeds_hz[lo]) / (speeds_hz[hi] - speeds_hz[lo]);
  return (1.0 - w) * table[lo] + w * table[hi];
}

class EmptyWorkspace final : public BearingWorkspace {};

}  // namespace

LinearBearing::LinearBearing(std::string name, const LinearBearingSpec& spec)
    : Bearing(std::move(name)), spec_(spec) {
  const auto fail = [this](const std::string& what) {
    throw std::invalid_argument(fmt::format("bearing '{}': {}", this->name(), what));
  };
  const std::size_t n = spec_.table_speeds_hz.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double f = spec_.table_speeds_hz[i];
    if (!std::isfinite(f) || (i > 0 && !(f > spec_.table_speeds_hz[i - 1]))) {
      fail(fmt::format("table speed[{}] = {} Hz; expected finite and increasing", i, f));
    }
  }
  const auto check_table = [&](const std::vector<Eigen::Matrix2d>& table, const char* what) {
    if (!table.empty() && table.size() != n) {
      fail(fmt::format("{} table has {} entries for {} speeds; expected one per speed", what,
                       table.size(), n));
    }
  };
  check_table(spec_.table_stiffness, "stiffness");
  check_table(spec_.table_damping, "damping");
}

LinearBearing::Matrices LinearBearing::matrices(double shaft_speed) const {
  Matrices m;
  const double f = shaft_speed / (2.0 * std::numbers::pi);
  m.stiffness = spec_.table_stiffness.empty()
                    ? spec_.stiffness
                    : interpolate(spec_.table_speeds_hz, spec_.table_stiffness, f);
  m.damping = spec_.table_damping.empty()
                  ? spec_.damping
                  : interpolate(spec_.table_speeds_hz, spec_.table_damping, f);
  m.stiffness += shaft_speed * spec_.speed_stiffness;
  m.damping += shaft_speed * spec_.speed_damping;
  return m;
}

std::unique_ptr<BearingWorkspace> LinearBearing::make_workspace() const {
  return std::make_unique<EmptyWorkspace>();
}

BearingOutput LinearBearing::evaluate(const BearingInput& in, BearingWorkspace&) const {
  const Matrices m = matrices(in.shaft_speed);
  BearingOutput out;
  out.force.head<2>() = -m.stiffness * in.position.head<2>() - m.damping * in.velocity.head<2>();
  return out;
}

// Exact: the differences do not apply.
BearingCoefficients LinearBearing::coefficients(const BearingInput& in, BearingWorkspace&, Differences) const {
  const Matrices m = matrices(in.shaft_speed);
  BearingCoefficients c;
  c.stiffness = m.stiffness;
  c.damping = m.damping;
  return c;
}

}  // namespace whirl
