// Validation of the singular-B first-order form: a disk (mass m_d) on a shaft spring k_s whose
// other end is a massless journal in a bearing with anisotropic, cross-coupled stiffness and
// damping (K_b, C_b to ground). The massless model (B singular, infinite eigenvalues filtered)
// must give the same finite eigenvalues as the same model with a tiny journal mass eps.
//
// Tolerance from the mass ratio: adding eps at the journal perturbs each finite eigenvalue to
// first order in eps (regular perturbation of a simple eigenvalue of the quadratic pencil):
// for the rotor modes |d lambda / lambda| ~ (eps / m_d) |x_j / x_d|^2 and the journal moves
// less than the disk; for the first-order journal roots (c lambda + k ~ 0 perturbed by
// eps lambda^2) the relative shift is eps |lambda| / c_b ~ 5e-8 * 3.5e3 / 2e3 ~ 1e-7 here.
// With eps / m_d = 1e-8 the bound 1e-6 leaves a factor > 10 over both estimates.
// The tiny mass adds two fast modes (lambda ~ -c_b / eps), far above the ones compared.
#include <gtest/gtest.h>

#include <cmath>

#include "stability/modal_solver.h"
#include "support/dense_system.h"

namespace whirl {
namespace {

constexpr double kDiskMass = 5.0, kShaft = 2e6, kMassRatio = 1e-8;

LinearSystem disk_on_journal(double journal_mass) {
  // DOFs: disk y, z (0, 1), journal y, z (2, 3).
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero(), c = m, k = m;
  m(0, 0) = m(1, 1) = kDiskMass;
  m(2, 2) = m(3, 3) = journal_mass;
  Eigen::Matrix2d kb, cb;
  kb << 5e6, 1.5e6, -2.5e6, 7e6;  // cross-coupled like a fluid film
  cb << 2000.0, 300.0, 300.0, 2600.0;
  for (int d = 0; d < 2; ++d) {
    k(d, d) += kShaft;
    k(d + 2, d + 2) += kShaft;
    k(d, d + 2) = k(d + 2, d) = -kShaft;
  }
  k.bottomRightCorner<2, 2>() += kb;
  c.bottomRightCorner<2, 2>() = cb;
  return test::dense_system(m, c, k, {{0, 1}, {2, 3}});
}

TEST(MasslessJournal, SameFiniteEigenvaluesAsTinyJournalMass) {
  ModalOptions o;
  o.modes = 8;  // more than exist
  const ModalResult massless = solve_modes(disk_on_journal(0.0), o);
  ASSERT_TRUE(massless.ok()) << massless.message;
  // A 4-DOF system with a rank-2 mass matrix has 2 * 2 + 2 = 6 finite eigenvalues: the two
  // rotor whirl pairs and the two first-order journal roots (here a complex pair, because
  // the bearing stiffness is cross-coupled).
  int finite = 0;
  for (const Mode& m : massless.modes) finite += m.frequency_hz > 0.0 ? 2 : 1;
  EXPECT_EQ(finite, 6);
  const int count = static_cast<int>(massless.modes.size());
  o.modes = count;
  const ModalResult tiny = solve_modes(disk_on_journal(kMassRatio * kDiskMass), o);
  ASSERT_TRUE(tiny.ok()) << tiny.message;
  ASSERT_EQ(tiny.modes.size(), massless.modes.size());
  constexpr double kTol = 100 * kMassRatio;
  for (int j = 0; j < count; ++j) {
    const std::complex<double> a = massless.modes[j].eigenvalue, b = tiny.modes[j].eigenvalue;
    EXPECT_LT(std::abs(a - b), kTol * std::abs(a)) << "mode " << j << ": " << a << " vs " << b;
  }
}

}  // namespace
}  // namespace whirl
