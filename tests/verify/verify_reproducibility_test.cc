// The run-up's lag-free onset (transient/whirl_growth.h) of the Laval rotor (cases/
// laval_circular.toml and laval_3lobe.toml with the closed-form short films, for CI time) does
// not move with the numerics once the seeding perturbation is on: within 1 % for IDA's rtol
// from 3e-7 to 3e-6 and the massless journals' nested force balance solved to 0.01 to 0.3 of
// IDA's tolerance (issue 17; the Reynolds-film figures are in docs/numerics.md).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/case_reader.h"
#include "stability/operating_point.h"
#include "support/cli_run.h"
#include "support/runup_options.h"
#include "transient/onset_detection.h"
#include "transient/runup.h"
#include "transient/verify_onsets.h"

namespace whirl {
namespace {

std::vector<std::string> short_films() {
  return {"bearings.0.film.model=short", "bearings.0.film.cavitation=gumbel", "bearings.1.film.model=short",
          "bearings.1.film.cavitation=gumbel"};
}

std::optional<double> growth_onset(const std::string& case_name, double rtol, double massless_accuracy) {
  std::vector<std::string> overrides = short_films();
  overrides.push_back(fmt::format("runup.rtol={}", rtol));
  const Model model = build_model(read_case(test::source_case(case_name), overrides));
  RunupOptions options = test::quiet();
  options.runup = verify_runup_spec(model.spec.runup);
  options.massless_accuracy = massless_accuracy;
  ModelWorkspace ws = model.make_workspace();
  options.initial_state = equilibrium_state(model, model.spec.runup.speed_start_hz, ws);
  const RunupResult r = run_runup(model, options);
  EXPECT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  return analyze_runup(r.recording, model, model.spec.runup.sample_rate).growth.onset_speed_hz;
}

void expect_reproducible(const std::string& case_name) {
  const auto reference = growth_onset(case_name, 1e-6, 0.1);
  ASSERT_TRUE(reference);
  for (const auto& [rtol, accuracy] : {std::pair{3e-7, 0.1}, {3e-6, 0.1}, {1e-6, 0.01}, {1e-6, 0.3}}) {
    const auto onset = growth_onset(case_name, rtol, accuracy);
    ASSERT_TRUE(onset) << "rtol " << rtol << ", balance " << accuracy;
    EXPECT_NEAR(*onset, *reference, 0.01 * *reference) << "rtol " << rtol << ", balance " << accuracy;
  }
}

TEST(VerifyReproducibility, CircularLavalOnsetHoldsOverTheTolerances) { expect_reproducible("laval_circular.toml"); }

TEST(VerifyReproducibility, ThreeLobeLavalOnsetHoldsOverTheTolerances) { expect_reproducible("laval_3lobe.toml"); }

}  // namespace
}  // namespace whirl
