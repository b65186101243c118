// docs/design.md §4.5: the two operating points of the linearization, the static equilibrium and
// the paper's "transient steady state" (Sec. 3.1: integrate at constant speed for
// settle_time, linearize about the final state), give the same eigenvalues for a stable
// rotor with a small unbalance. The Laval rotor of App. A.1 at 150 Hz (below its onset),
// short films, unbalance 1e-10 kg m: the unbalance orbit is ~1e-10 m, ~3e-6 of the
// clearance, and the eigenvalues move to first order in it, so 1e-4 relative is a bound
// with a margin of 30; with the case's own unbalance (10e-6 kg m, 8.9 N at 150 Hz) they
// differ by up to 30 %, which the second test shows (the comparison can fail).
#include <gtest/gtest.h>
#include <unistd.h>

#include <complex>
#include <nlohmann/json.hpp>

#include "support/cli_run.h"

namespace whirl::test {
namespace {

std::vector<std::complex<double>> eigenvalues(const std::string& about, const std::string& unbalance_kg) {
  const CliRun run = run_whirl(
      "modes " + source_case("laval_circular.toml") + " --speed 150 --json --quiet" +
      " --set campbell.linearize_about=" + about +
      " --set rotor.unbalance.0.mass=" + unbalance_kg +
      " --set bearings.0.film.model=short --set bearings.1.film.model=short"
      " --set bearings.0.film.cavitation=gumbel --set bearings.1.film.cavitation=gumbel");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::complex<double>> out;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  for (const auto& m : summary["modes"])
    out.emplace_back(m["real_part"].get<double>(), 2 * M_PI * m["frequency_hz"].get<double>());
  return out;
}

double largest_relative_difference(const std::vector<std::complex<double>>& a,
                                   const std::vector<std::complex<double>>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::abs(a[i]));
  return worst;
}

TEST(StabilityOperatingPoints, EquilibriumAndTransientSteadyStateAgreeForSmallUnbalance) {
  const auto eq = eigenvalues("equilibrium", "1e-10");
  ASSERT_EQ(eq.size(), 4u);
  EXPECT_LT(largest_relative_difference(eq, eigenvalues("transient", "1e-10")), 1e-4);
}

TEST(StabilityOperatingPoints, LargeUnbalanceMovesTheTransientOperatingPoint) {
  EXPECT_GT(largest_relative_difference(eigenvalues("equilibrium", "10e-6"),
                                        eigenvalues("transient", "10e-6")), 1e-2);
}

}  // namespace
}  // namespace whirl::test
