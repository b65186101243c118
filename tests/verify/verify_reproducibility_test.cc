// The lag-free onset of verify's run-up of the Laval rotor (cases/laval_circular.toml with the
// closed-form short films, for CI time: seeded, without the unbalance) does not move with the
// numerics: within 1 % for IDA's rtol from 3e-7 to 3e-6 and the massless journals' nested
// force balance solved to 0.01 to 0.3 of IDA's tolerance (issue 17). Without the seed the
// three-lobe threshold onset moved by 2.8 % over the balance tolerances (README, "Why the
// run-up onset lags").
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/case_reader.h"
#include "stability/operating_point.h"
#include "support/cli_run.h"
#include "support/runup_options.h"
#include "transient/onset_detection.h"
#include "transient/runup.h"
#include "transient/verify_onsets.h"
#include "transient/whirl_cycles.h"

namespace whirl {
namespace {

std::vector<std::string> short_films() {
  return {"bearings.0.film.model=short", "bearings.0.film.cavitation=gumbel", "bearings.1.film.model=short",
          "bearings.1.film.cavitation=gumbel"};
}

std::optional<double> seeded_onset(const std::string& case_name, double rtol, double massless_accuracy) {
  std::vector<std::string> overrides = short_films();
  overrides.push_back(fmt::format("runup.rtol={}", rtol));
  // verify's run-up: the case's seed, the unbalance left out ([verify] unbalance = false).
  const Model model = autonomous_model(read_case(test::source_case(case_name), overrides));
  RunupOptions options = test::quiet();
  options.runup = verify_runup_spec(model, model.spec.runup);
  options.massless_accuracy = massless_accuracy;
  ModelWorkspace ws = model.make_workspace();
  options.initial_state = equilibrium_state(model, model.spec.runup.speed_start_hz, ws);
  const RunupResult r = run_runup(model, options);
  EXPECT_EQ(r.status, RunupStatus::kCompleted) << r.message;
  const RunupAnalysis a = analyze_runup(r.recording, model, model.spec.runup.sample_rate);
  return a.growth.onset_speed_hz;
}

void expect_reproducible(const std::string& case_name) {
  const auto reference = seeded_onset(case_name, 1e-6, 0.1);
  ASSERT_TRUE(reference);
  for (const auto& [rtol, accuracy] : {std::pair{3e-7, 0.1}, {3e-6, 0.1}, {1e-6, 0.01}, {1e-6, 0.3}}) {
    const auto onset = seeded_onset(case_name, rtol, accuracy);
    ASSERT_TRUE(onset) << "rtol " << rtol << ", balance " << accuracy;
    EXPECT_NEAR(*onset, *reference, 0.01 * *reference) << "rtol " << rtol << ", balance " << accuracy;
  }
}

TEST(VerifyReproducibility, CircularLavalGrowthOnsetHoldsOverTheTolerances) { expect_reproducible("laval_circular.toml"); }

// The Reynolds-film Laval cases take minutes per run-up, too long for CI: their
// reproducibility was measured once (docs/numerics.md, "The lag-free onset along the damping map").

}  // namespace
}  // namespace whirl
