// Unit tests of solve_modes (stability/modal_solver.h): closed-form spring-mass chains on
// both paths, filters (rigid ring angles, infinite eigenvalues of massless DOFs, penalty
// modes), per-mode quantities, whirl sign, dense/Spectra agreement on a 120-DOF gyroscopic
// chain, and input errors.
#include "stability/modal_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "stability/mode_tracking.h"
#include "support/dense_system.h"

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;

// Fixed-fixed chain of n equal masses m and n + 1 equal springs k (one DOF per mass).
LinearSystem fixed_chain(int n, double m, double k) {
  Eigen::MatrixXd kk = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    kk(i, i) = 2.0 * k;
    if (i + 1 < n) kk(i, i + 1) = kk(i + 1, i) = -k;
  }
  return test::dense_system(m * Eigen::MatrixXd::Identity(n, n), Eigen::MatrixXd::Zero(n, n), kk);
}

// Chain frequencies: w_j = 2 sqrt(k/m) sin(j pi / (2 (n + 1))) (e.g. Meirovitch, Fundamentals
// of Vibrations, lumped string / spring-mass chain with fixed ends).
double chain_frequency(int j, int n, double m, double k) {
  return 2.0 * std::sqrt(k / m) * std::sin(j * kPi / (2.0 * (n + 1)));
}

// The tolerance of eigenvalues from either path on well-separated, well-conditioned
// problems: Spectra converges to a relative residual 1e-10 on mu (ModalOptions::tolerance);
// the dense QR is backward stable (~1e-15). 1e-9 leaves a factor 10 for the conditioning.
constexpr double kEigenTol = 1e-9;

TEST(ModalSolver, FixedChainMatchesClosedFormOnBothPaths) {
  const int n = 60;
  const double m = 0.5, k = 2e5;
  const LinearSystem s = fixed_chain(n, m, k);
  for (ModalMethod method : {ModalMethod::kDense, ModalMethod::kSparse}) {
    ModalOptions o;
    o.method = method;
    o.modes = 8;
    const ModalResult r = solve_modes(s, o);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.method, method);
    ASSERT_EQ(r.modes.size(), 8u);
    for (int j = 0; j < 8; ++j) {
      const double w = chain_frequency(j + 1, n, m, k);
      EXPECT_NEAR(r.modes[j].frequency_hz, w / (2 * kPi), kEigenTol * w / (2 * kPi));
      EXPECT_NEAR(r.modes[j].real_part, 0.0, kEigenTol * w);
      // Mode shape sin(i j pi / (n + 1)) (same source).
      Eigen::VectorXcd exact(n);
      for (int i = 0; i < n; ++i) exact(i) = std::sin((i + 1) * (j + 1) * kPi / (n + 1));
      EXPECT_GT(mac(exact, r.modes[j].shape), 1.0 - 1e-9);
      // Undamped: the round-off real part (either sign) is neutral, not growth.
      EXPECT_FALSE(r.modes[j].growing) << "Re " << r.modes[j].real_part;
    }
    EXPECT_TRUE(r.stable());
  }
}

// The stability test Re(lambda) > growth_tolerance |lambda| on one oscillator of damping
// ratio zeta: zeta = -1e-6 grows, +1e-6 and -1e-9 (round-off size, inside 1e-8) do not.
TEST(ModalSolver, GrowthNeedsADampingRatioBelowMinusTheTolerance) {
  const double w = 2 * kPi * 50.0;
  for (const auto& [zeta, grows] : {std::pair{-1e-6, true}, {1e-6, false}, {-1e-9, false}}) {
    const ModalResult r = solve_modes(test::dense_system(Eigen::MatrixXd::Identity(1, 1),
                                                         Eigen::MatrixXd::Constant(1, 1, 2 * zeta * w),
                                                         Eigen::MatrixXd::Constant(1, 1, w * w)));
    ASSERT_EQ(r.modes.size(), 1u);
    EXPECT_EQ(r.modes[0].growing, grows) << "zeta " << zeta;
    EXPECT_EQ(r.stable(), !grows);
    EXPECT_NEAR(growth_margin(r.modes[0].eigenvalue, 1e-8), -zeta * w - 1e-8 * w, 1e-12 * w);
  }
}

TEST(ModalSolver, OneDofQuantitiesAndOverdampedMode) {
  // m x'' + c x' + k x = 0: lambda = -zeta wn +- i wn sqrt(1 - zeta^2).
  const double m = 2.0, k = 8e4, wn = std::sqrt(k / m);
  const double zeta = 0.05, c = 2.0 * zeta * std::sqrt(k * m);
  ModalResult r = solve_modes(test::dense_system(Eigen::MatrixXd::Constant(1, 1, m),
                                                Eigen::MatrixXd::Constant(1, 1, c),
                                                Eigen::MatrixXd::Constant(1, 1, k)));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.modes.size(), 1u);
  const Mode& mode = r.modes[0];
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(mode.frequency_hz, wd / (2 * kPi), 1e-12 * wd);
  EXPECT_NEAR(mode.real_part, -zeta * wn, 1e-12 * wn);
  EXPECT_NEAR(mode.damping_ratio, zeta, 1e-12);
  EXPECT_NEAR(mode.log_decrement, 2 * kPi * zeta / std::sqrt(1 - zeta * zeta), 1e-11);
  EXPECT_TRUE(r.stable());

  // zeta = 2: two real roots -wn (2 +- sqrt(3)), frequency 0, no whirl.
  const double c2 = 2.0 * 2.0 * std::sqrt(k * m);
  r = solve_modes(test::dense_system(Eigen::MatrixXd::Constant(1, 1, m),
                                    Eigen::MatrixXd::Constant(1, 1, c2),
                                    Eigen::MatrixXd::Constant(1, 1, k)));
  ASSERT_EQ(r.modes.size(), 2u);
  for (const Mode& md : r.modes) {
    EXPECT_EQ(md.frequency_hz, 0.0);
    EXPECT_EQ(md.damping_ratio, 1.0);
    EXPECT_EQ(md.whirl, Whirl::kNone);
    EXPECT_TRUE(std::isinf(md.log_decrement) && md.log_decrement > 0);
  }
  // Lowest |lambda| first among equal frequencies.
  EXPECT_NEAR(r.modes[0].real_part, -wn * (2 - std::sqrt(3.0)), 1e-10 * wn);
  EXPECT_NEAR(r.modes[1].real_part, -wn * (2 + std::sqrt(3.0)), 1e-10 * wn);
}

TEST(ModalSolver, WhirlSignOfHandExample) {
  // y = cos wt, z = sin wt (forward, from +y toward +z): (Y, Z) = (1, -i).
  Eigen::VectorXcd forward(2), backward(2), planar(2), mixed(4);
  forward << 1.0, std::complex<double>(0, -1);
  backward << 1.0, std::complex<double>(0, 1);
  planar << 1.0, 0.5;
  mixed << 1.0, std::complex<double>(0, -1), 1.0, std::complex<double>(0, 1);
  const std::vector<std::pair<int, int>> one = {{0, 1}}, two = {{0, 1}, {2, 3}};
  EXPECT_EQ(classify_whirl(forward, one), Whirl::kForward);
  EXPECT_EQ(classify_whirl(backward, one), Whirl::kBackward);
  EXPECT_EQ(classify_whirl(planar, one), Whirl::kNone);
  EXPECT_EQ(classify_whirl(mixed, two), Whirl::kMixed);
}

TEST(ModalSolver, RigidRingAngleIsFiltered) {
  // DOF 0: mass-spring (w = 100 rad/s); DOF 1: a ring angle with inertia J and drag c_r but
  // no restoring torque (K column zero): eigenvalues 0 (rigid) and -c_r / J.
  Eigen::MatrixXd m(2, 2), c(2, 2), k(2, 2);
  m << 1.0, 0.0, 0.0, 1e-6;
  c << 0.0, 0.0, 0.0, 1e-3;
  k << 1e4, 0.0, 0.0, 0.0;
  LinearSystem s = test::dense_system(m, c, k);
  s.ring_angle_dofs = {1};
  const ModalResult r = solve_modes(s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.rigid_filtered, 1);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_NEAR(r.modes[0].real_part, -1e3, 1e-9 * 1e3);  // -c_r / J, frequency 0
  EXPECT_NEAR(r.modes[1].frequency_hz, 100.0 / (2 * kPi), 1e-9);
}

TEST(ModalSolver, MasslessUndampedNodeIsCondensedOnBothPaths) {
  // Mass m - spring k1 - massless node - spring k2 - ground: the springs act in series,
  // w^2 = k1 k2 / ((k1 + k2) m); the massless node gives only infinite eigenvalues (defective:
  // neither mass nor damping on its row), which must not show up.
  const double m = 3.0, k1 = 4e5, k2 = 6e5;
  Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(2, 2), c = Eigen::MatrixXd::Zero(2, 2), k(2, 2);
  mm(0, 0) = m;
  k << k1, -k1, -k1, k1 + k2;
  const double w = std::sqrt(k1 * k2 / (k1 + k2) / m);
  ModalOptions o;
  o.modes = 4;
  const ModalResult r = solve_modes(test::dense_system(mm, c, k), o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_NEAR(r.modes[0].frequency_hz, w / (2 * kPi), 1e-12 * w);
  // Shape: the node follows statically, q_node = k1 / (k1 + k2) q_mass.
  EXPECT_NEAR(std::abs(r.modes[0].shape(1) / r.modes[0].shape(0)), k1 / (k1 + k2), 1e-12);

  // The same inside a 40-DOF chain forced onto the sparse path: the two paths agree.
  const int n = 40;
  LinearSystem chain = fixed_chain(n, 1.0, 1e4);
  Eigen::SparseMatrix<double> mass = chain.mass;
  mass.coeffRef(20, 20) = 0.0;  // a massless, undamped node in the middle
  mass.prune(0.0);
  chain.mass = mass;
  o.modes = 6;
  o.method = ModalMethod::kDense;
  const ModalResult dense = solve_modes(chain, o);
  o.method = ModalMethod::kSparse;
  const ModalResult sparse = solve_modes(chain, o);
  ASSERT_TRUE(dense.ok() && sparse.ok()) << dense.message << sparse.message;
  ASSERT_EQ(dense.modes.size(), 6u);
  ASSERT_EQ(sparse.modes.size(), 6u);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(sparse.modes[j].frequency_hz, dense.modes[j].frequency_hz,
                kEigenTol * dense.modes[j].frequency_hz);
    EXPECT_GT(mac(sparse.modes[j].shape, dense.modes[j].shape), 1.0 - 1e-8);
  }
}

TEST(ModalSolver, SoftPenaltyModeIsReportedSeparately) {
  // Two masses: DOF 0 on a structural spring (w0 = 100 rad/s), DOF 1 on a penalty spring
  // so soft that its mode (w1 = 150 rad/s) falls in the reported range.
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2), c = Eigen::MatrixXd::Zero(2, 2),
                  k = Eigen::MatrixXd::Zero(2, 2);
  k(0, 0) = 1e4;
  k(1, 1) = 2.25e4;
  LinearSystem s = test::dense_system(m, c, k);
  s.penalty_dofs = {1};
  ModalOptions o;
  o.modes = 1;
  ModalResult r = solve_modes(s, o);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_NEAR(r.modes[0].frequency_hz, 100.0 / (2 * kPi), 1e-9);
  EXPECT_TRUE(r.penalty_modes.empty());  // 150 rad/s lies above the one mode reported
  o.modes = 2;
  r = solve_modes(s, o);
  ASSERT_EQ(r.modes.size(), 1u);  // only one structural mode exists
  EXPECT_TRUE(r.penalty_modes.empty());
  s.stiffness.coeffRef(1, 1) = 0.25e4;  // penalty mode at 50 rad/s, below the structural one
  r = solve_modes(s, o);
  ASSERT_EQ(r.modes.size(), 1u);
  ASSERT_EQ(r.penalty_modes.size(), 1u);
  EXPECT_NEAR(r.penalty_modes[0].frequency_hz, 50.0 / (2 * kPi), 1e-9);
}

// 60 nodes with (y, z) each: a chain with anisotropic springs, damping to ground and a skew
// (gyroscopic-like) velocity coupling Omega g between y and z at every node.
LinearSystem gyroscopic_chain(int nodes, double omega) {
  const int n = 2 * nodes;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), c = m, k = m;
  for (int i = 0; i < nodes; ++i) {
    const int y = 2 * i, z = y + 1;
    m(y, y) = m(z, z) = 1.0 + 0.3 * std::sin(0.7 * i);
    const double g = 0.02 * (1.0 + 0.5 * std::cos(1.3 * i));
    c(y, z) = omega * g;
    c(z, y) = -omega * g;
    c(y, y) = 0.5;
    c(z, z) = 0.8;
    for (int d = 0; d < 2; ++d) {
      const double kd = d == 0 ? 1e5 : 1.3e5;
      k(y + d, y + d) += 2 * kd;
      if (i + 1 < nodes) {
        k(y + d, y + d + 2) -= kd;
        k(y + d + 2, y + d) -= kd;
      }
    }
  }
  LinearSystem s = test::dense_system(m, c, k);
  for (int i = 0; i < nodes; ++i) s.lateral_pairs.push_back({2 * i, 2 * i + 1});
  return s;
}

TEST(ModalSolver, DenseAndSpectraAgreeOnGyroscopicChain) {
  const LinearSystem s = gyroscopic_chain(60, 800.0);
  ModalOptions o;
  o.modes = 12;
  o.method = ModalMethod::kDense;
  const ModalResult dense = solve_modes(s, o);
  o.method = ModalMethod::kSparse;
  const ModalResult sparse = solve_modes(s, o);
  ASSERT_TRUE(dense.ok()) << dense.message;
  ASSERT_TRUE(sparse.ok()) << sparse.message;
  ASSERT_EQ(dense.modes.size(), 12u);
  ASSERT_EQ(sparse.modes.size(), 12u);
  for (int j = 0; j < 12; ++j) {
    const std::complex<double> a = dense.modes[j].eigenvalue, b = sparse.modes[j].eigenvalue;
    EXPECT_LT(std::abs(a - b), kEigenTol * std::abs(a)) << "mode " << j;
    EXPECT_GT(mac(dense.modes[j].shape, sparse.modes[j].shape), 1.0 - 1e-8) << "mode " << j;
    EXPECT_EQ(dense.modes[j].whirl, sparse.modes[j].whirl) << "mode " << j;
  }
}

TEST(ModalSolver, BadInputThrows) {
  LinearSystem s = fixed_chain(3, 1.0, 1.0);
  s.lateral_pairs = {{0, 3}};
  EXPECT_THROW(solve_modes(s), std::invalid_argument);
  s = fixed_chain(3, 1.0, 1.0);
  s.damping.resize(2, 2);
  EXPECT_THROW(solve_modes(s), std::invalid_argument);
  ModalOptions o;
  o.modes = 0;
  EXPECT_THROW(solve_modes(fixed_chain(3, 1.0, 1.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
