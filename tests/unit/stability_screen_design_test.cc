// Unit tests of stability/screen_design.h: the margins drawn from a Campbell sweep (least
// damping per speed, onset from the crossing or from the first unstable speed, failures)
// and the order of designs (stable, unstable by onset speed, failed, invalid; ties by index).
#include "stability/screen_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace whirl {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Two modes over three speeds; mode 1 is absent at the first speed.
CampbellResult two_modes(double last_damping_of_mode_1) {
  CampbellResult c;
  c.speeds_hz = {100.0, 200.0, 300.0};
  c.status.resize(3);
  TrackedMode a, b;
  a.id = 0;
  a.frequency_hz = {50.0, 51.0, 52.0};
  a.damping_ratio = {0.3, 0.2, 0.1};
  b.id = 1;
  b.frequency_hz = {kNan, 80.0, 81.0};
  b.damping_ratio = {kNan, 0.05, last_damping_of_mode_1};
  c.modes = {a, b};
  return c;
}

TEST(ScreenDesign, MarginsOfAStableSweep) {
  const ScreenDesignResult r = design_margins(two_modes(0.02));
  EXPECT_EQ(r.status, DesignStatus::kOk);
  EXPECT_TRUE(r.stable);
  EXPECT_TRUE(r.swept);
  EXPECT_FALSE(r.onset_speed_hz);
  EXPECT_EQ(*r.min_damping_ratio, 0.02);
  EXPECT_EQ(*r.min_damping_speed_hz, 300.0);
  EXPECT_EQ(r.min_damping_curve, (std::vector<double>{0.3, 0.05, 0.02}));
  EXPECT_EQ(r.speeds_hz, (std::vector<double>{100.0, 200.0, 300.0}));
  EXPECT_TRUE(r.message.empty());
}

// The verdict is the sweep's (run_campbell gives every growing mode an onset): a round-off
// damping ratio of an undamped mode (-7e-19, the probe's tab.toml) does not make a design
// unstable, as the negative damping ratio once did.
TEST(ScreenDesign, ANeutralModeWithoutAnOnsetIsStable) {
  const ScreenDesignResult r = design_margins(two_modes(-7e-19));
  EXPECT_TRUE(r.stable);
  EXPECT_FALSE(r.onset_speed_hz);
  EXPECT_EQ(*r.min_damping_ratio, -7e-19);
  EXPECT_TRUE(r.message.empty());
}

TEST(ScreenDesign, TheSweepsOnsetWinsAndFailedSpeedsAreCounted) {
  CampbellResult c = two_modes(-0.01);
  Crossing onset;
  onset.speed_hz = 250.0;
  onset.frequency_hz = 80.5;
  onset.mode_id = 1;
  c.onset = onset;
  c.status[0] = {false, "speed 100 Hz: no equilibrium"};
  c.status[1] = {false, "speed 200 Hz: no equilibrium"};
  const ScreenDesignResult r = design_margins(c);
  EXPECT_EQ(r.status, DesignStatus::kFailed);
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(*r.onset_speed_hz, 250.0);
  EXPECT_EQ(*r.onset_mode_id, 1);
  EXPECT_EQ(r.message, "speed 100 Hz: no equilibrium (and 1 more speeds failed)");
}

ScreenDesign design(std::size_t index, DesignStatus status, bool stable, std::optional<double> onset,
                    std::optional<double> min_damping) {
  ScreenDesign d;
  d.index = index;
  d.result.status = status;
  d.result.stable = stable;
  d.result.onset_speed_hz = onset;
  d.result.min_damping_ratio = min_damping;
  return d;
}

TEST(ScreenDesign, RankingStableThenUnstableByOnsetThenFailedThenInvalid) {
  const std::vector<ScreenDesign> designs = {
      design(0, DesignStatus::kInvalid, false, {}, {}),
      design(1, DesignStatus::kOk, false, 250.0, -0.01),
      design(2, DesignStatus::kFailed, false, {}, 0.5),
      design(3, DesignStatus::kOk, true, {}, 0.02),
      design(4, DesignStatus::kOk, false, 300.0, -0.02),
      design(5, DesignStatus::kOk, true, {}, 0.04),
      design(6, DesignStatus::kOk, false, 250.0, 0.01),
      design(7, DesignStatus::kOk, true, {}, 0.04),
  };
  // 5 before 7: equal margins, the lower index first; 6 before 1: equal onsets, more damping.
  EXPECT_EQ(rank_designs(designs), (std::vector<std::size_t>{5, 7, 3, 4, 6, 1, 2, 0}));
}

}  // namespace
}  // namespace whirl
