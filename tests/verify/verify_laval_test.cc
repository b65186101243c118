// `whirl verify` on the paper's Laval rotor (App. A.1): the linear onset of instability and
// the lag-free onset of the seeded run-up without the unbalance (the autonomous system the
// linear analysis describes; README, "Why the run-up onset lags") agree within
// [verify].tolerance <= 0.05, and here within half of it: room for the numerics to move, not
// for a wrong coefficient. The shipped cases' run-ups end shortly after the onset region; the
// Campbell sweep is cut to the same speeds here (23 speeds up to 600 Hz), to keep CI within a
// few minutes.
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

// The checks both cases share: the growth onsets compared and agreeing within half the
// tolerance, the run-up seeded and without the unbalance, the threshold onset reported.
void expect_agreement(const nlohmann::json& j) {
  EXPECT_TRUE(j["agree"].get<bool>()) << j.dump(2);
  EXPECT_EQ(j["onset_compared"], "growth");
  EXPECT_FALSE(j["unbalance"].get<bool>());
  ASSERT_TRUE(j["perturbation"].is_object());
  EXPECT_LE(j["tolerance"].get<double>(), 0.05);
  ASSERT_TRUE(j["linear_onset_speed_hz"].is_number());
  ASSERT_TRUE(j["runup_growth_onset_speed_hz"].is_number());
  ASSERT_TRUE(j["runup_onset_speed_hz"].is_number());
  EXPECT_LT(j["relative_difference"].get<double>(), 0.5 * j["tolerance"].get<double>()) << j.dump(2);
  // The threshold onset lags the linear one by the growth time during the ramp.
  EXPECT_GT(j["runup_onset_speed_hz"].get<double>(), j["linear_onset_speed_hz"].get<double>());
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
// case too, and the lobes raise the linear and the lag-free run-up onset by more than 10 %.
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
  EXPECT_GT(lobed["runup_growth_onset_speed_hz"].get<double>(), 1.1 * circular_onset);
}

}  // namespace
}  // namespace whirl::test
