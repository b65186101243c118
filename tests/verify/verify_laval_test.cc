// `whirl verify` on the paper's Laval rotor (App. A.1): the linear onset of instability and
// the onset of subsynchronous whirl in the nonlinear run-up agree within [verify].tolerance.
// The Laval cases compare the threshold-crossing onset without the seed ([verify] onset =
// "threshold"; README, "Why the run-up onset lags": their seeded growth does not follow
// Re lambda about the static equilibrium). The shipped cases' run-ups end shortly after the
// onset region; the Campbell sweep is cut to the same speeds here (23 speeds up to 600 Hz),
// to keep CI within a few minutes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

nlohmann::json verify(const std::string& case_name, int* exit_code) {
  const CliRun run = run_whirl("verify " + source_case(case_name) +
                               " --quiet --json --set 'campbell.speeds={from=50,to=600,count=23}'");
  *exit_code = run.exit_code;
  EXPECT_FALSE(run.out.empty()) << run.err;
  return nlohmann::json::parse(run.out);
}

// The checks both cases share: agreement of the threshold onsets, the keys of the growth
// comparison present (reported, not judged), no seed.
void expect_agreement(const nlohmann::json& j) {
  EXPECT_TRUE(j["agree"].get<bool>()) << j.dump(2);
  EXPECT_EQ(j["onset_compared"], "threshold");
  ASSERT_TRUE(j["linear_onset_speed_hz"].is_number());
  ASSERT_TRUE(j["runup_onset_speed_hz"].is_number());
  EXPECT_LE(j["threshold_relative_difference"].get<double>(), j["tolerance"].get<double>());
  EXPECT_TRUE(j["growth_rates"].is_array());
  EXPECT_TRUE(j["perturbation"].is_null());
  // The run-up onset lags the linear one (growth time during the ramp), never leads it by
  // more than a spectrogram window's speed change.
  EXPECT_GT(j["runup_onset_speed_hz"].get<double>(), 0.95 * j["linear_onset_speed_hz"].get<double>());
}

TEST(VerifyLaval, CircularLinearAndRunupOnsetsAgree) {
  int code = -1;
  const auto j = verify("laval_circular.toml", &code);
  EXPECT_EQ(code, 0) << j.dump(2);
  expect_agreement(j);
  // Oil whirl: the whirl frequency at the onset is close to half the running speed.
  const double ratio = j["linear_frequency_hz"].get<double>() / j["linear_onset_speed_hz"].get<double>();
  EXPECT_NEAR(ratio, 0.5, 0.05);
}

// The paper (Sec. 3.1, Fig. 7b) finds no self-excited motion with three lobes of 10 %; with
// App. A.1's parameters whirl's films find that the lobes raise the onset and do not remove
// it (decided, README "Reproducing the paper"). Asserted: both analyses agree on the 3-lobe
// case too, and the lobes raise both onsets by more than 10 %.
TEST(VerifyLaval, ThreeLobeOnsetsAgreeAndLieAboveTheCircularOnset) {
  int code = -1;
  const auto lobed = verify("laval_3lobe.toml", &code);
  EXPECT_EQ(code, 0) << lobed.dump(2);
  expect_agreement(lobed);
  const CliRun circular = run_whirl("campbell " + source_case("laval_circular.toml") +
                                    " --quiet --json --speeds 50:600:23");
  ASSERT_EQ(circular.exit_code, 0) << circular.err;
  const double circular_onset = nlohmann::json::parse(circular.out)["onset"]["speed_hz"].get<double>();
  EXPECT_GT(lobed["linear_onset_speed_hz"].get<double>(), 1.1 * circular_onset);
  EXPECT_GT(lobed["runup_onset_speed_hz"].get<double>(), 1.1 * circular_onset);
}

}  // namespace
}  // namespace whirl::test
