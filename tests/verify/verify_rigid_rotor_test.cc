// `whirl verify` on a rigid rotor in short bearings on a 50 Hz/s linear ramp
// (cases/rigid_rotor_short_bearing.toml) against Lund's criterion (Lund 1966; Friswell et al.
// 2010, Sec. 5.5-5.6, closed form in support/short_bearing_stability.h): verify agreeing with
// the default tolerance (0.05), the run-up's lag-free onset (its measured growth rate
// crossing zero) within it of the criterion, also for a 25 kg rotor whose growth band lies
// 30 Hz above the onset; in Reynolds films within half the tolerance of the linear onset; and
// the onset reproducible within 1 % for rtol 3e-7 to 3e-6.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <numbers>

#include "support/cli_run.h"
#include "support/short_bearing_stability.h"

namespace whirl::test {
namespace {

nlohmann::json verify(const std::string& extra, int* exit_code) {
  const CliRun run = run_whirl("verify " + source_case("rigid_rotor_short_bearing.toml") + " --quiet --json " + extra);
  *exit_code = run.exit_code;
  EXPECT_FALSE(run.out.empty()) << run.err;
  return nlohmann::json::parse(run.out);
}

double lund_onset_hz() {
  const double load = kRotorMass * kGravity, two_pi = 2 * std::numbers::pi;
  return rigid_rotor_threshold(ShortBearingGeometry{}, kRotorMass, load, two_pi * 60, two_pi * 2000) / two_pi;
}

TEST(VerifyRigidRotor, LagFreeOnsetMatchesLundsCriterion) {
  int code = -1;
  const auto j = verify("", &code);
  EXPECT_EQ(code, 0) << j.dump(2);
  EXPECT_TRUE(j["agree"].get<bool>());
  EXPECT_LE(j["tolerance"].get<double>(), 0.05);
  const double lund = lund_onset_hz();
  EXPECT_NEAR(j["linear_onset_speed_hz"].get<double>(), lund, 1e-5 * lund);
  ASSERT_TRUE(j["runup_growth_onset_speed_hz"].is_number()) << j.dump(2);
  // The target, 3 % (measured: 184.19 Hz, -0.15 %, with the load-scaled seed and
  // the clearance-scaled atol of verify's run-up).
  EXPECT_NEAR(j["runup_growth_onset_speed_hz"].get<double>(), lund, 0.03 * lund);
  ASSERT_GE(j["growth_rates"].size(), 3u);
  for (const auto& g : j["growth_rates"]) EXPECT_GT(g["measured_per_s"].get<double>(), 0.0);
  EXPECT_EQ(j["perturbation"]["seed"].get<int>(), 1);
}

// A 25 kg rotor (eps0 0.7 at the onset), run to 330 Hz: the whirl clears 20x the seed only
// 31 Hz above the onset, and its rates span 12 Hz, low by up to 11 % at the top where it starts
// to saturate; the straight rate line's zero was 6 % low (217.1 Hz), the damping map's moved by
// the rates' mean offset is +0.36 % (docs/numerics.md, "The lag-free onset along the damping map").
TEST(VerifyRigidRotor, HeavyRotorOnsetFarBelowTheGrowthBandMatchesLund) {
  int code = -1;
  const auto j = verify("--set rotor.nodes.0.mass=25kg --set runup.speed_end=330 --set runup.duration=3.6", &code);
  EXPECT_EQ(code, 0) << j.dump(2);
  const double mass = 25.0, two_pi = 2 * std::numbers::pi;
  // Bracketed by the run's speeds: below ~130 Hz (eps > 0.75) gamma^2 < 0, and the criterion
  // changes sign through a pole there, which a bracket from 60 Hz would catch.
  const double lund = rigid_rotor_threshold(ShortBearingGeometry{}, mass, mass * kGravity, two_pi * 150, two_pi * 330) / two_pi;
  EXPECT_NEAR(j["linear_onset_speed_hz"].get<double>(), lund, 1e-5 * lund);
  ASSERT_TRUE(j["runup_growth_onset_speed_hz"].is_number()) << j.dump(2);
  EXPECT_NEAR(j["runup_growth_onset_speed_hz"].get<double>(), lund, 0.03 * lund);
  ASSERT_GE(j["growth_rates"].size(), 3u);
  EXPECT_GT(j["growth_rates"][0]["speed_hz"].get<double>(), lund + 20.0);  // the band far above
}

// The rigid rotor in Reynolds 48x12 films (smooth cavitation; no closed form): the rate line
// gave no onset, so verify disagreed on a model whose rates follow Re lambda within 4 % RMS;
// along the damping map the onset is +0.24 %.
TEST(VerifyRigidRotor, ReynoldsFilmsOnsetAgreesWithTheLinearOne) {
  int code = -1;
  const auto j = verify("--set bearings.0.film.model=reynolds --set bearings.0.film.cavitation=smooth "
                        "--set bearings.0.film.grid=[48,12]", &code);
  EXPECT_EQ(code, 0) << j.dump(2);
  ASSERT_TRUE(j["runup_growth_onset_speed_hz"].is_number() && j["linear_onset_speed_hz"].is_number()) << j.dump(2);
  const double linear = j["linear_onset_speed_hz"].get<double>();
  EXPECT_NEAR(j["runup_growth_onset_speed_hz"].get<double>(), linear, 0.025 * linear);  // half the tolerance
  EXPECT_LT(j["growth_difference"].get<double>(), 0.1);
}

TEST(VerifyRigidRotor, LagFreeOnsetIsReproducibleOverTheTolerances) {
  int code = -1;
  const double reference = verify("", &code)["runup_growth_onset_speed_hz"].get<double>();
  for (const char* rtol : {"3e-7", "3e-6"}) {
    const auto j = verify(std::string("--set runup.rtol=") + rtol, &code);
    ASSERT_TRUE(j["runup_growth_onset_speed_hz"].is_number()) << rtol;
    EXPECT_NEAR(j["runup_growth_onset_speed_hz"].get<double>(), reference, 0.01 * reference) << "rtol " << rtol;
  }
}

}  // namespace
}  // namespace whirl::test
