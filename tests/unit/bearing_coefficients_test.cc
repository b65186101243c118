// Unit tests of Bearing::coefficients(), the central finite differences of evaluate():
// on a linear bearing they must give its matrices, and on a ring bearing whose loads are
// known polynomials of every input they must give each column with the docs/design.md §2 sign
// (stiffness = -dF/dq, damping = -dF/dq', ring speed = -dF/d(ring speed)); the shaft speed,
// a parameter, has no column.
#include <gtest/gtest.h>

#include <cmath>

#include "bearing/bearing.h"
#include "bearing/linear_bearing.h"

namespace whirl {
namespace {

class EmptyWorkspace final : public BearingWorkspace {};

// A linear bearing seen through the finite-difference default (clearance 20 um).
class FiniteDifferenceLinear final : public Bearing {
 public:
  explicit FiniteDifferenceLinear(const LinearBearingSpec& spec)
      : Bearing("fd"), linear_("fd", spec) {}
  int num_positions() const override { return 2; }
  bool has_ring() const override { return false; }
  std::vector<double> clearances() const override { return {20e-6}; }
  std::unique_ptr<BearingWorkspace> make_workspace() const override {
    return linear_.make_workspace();
  }
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace& ws) const override {
    return linear_.evaluate(in, ws);
  }
  const LinearBearing& linear() const { return linear_; }

 private:
  LinearBearing linear_;
};

// Ring bearing with loads quadratic in the inputs (central differences are exact for
// quadratics, so any error is a wrong column, sign or step bookkeeping):
//   F = -A p - B v + a w_R + b Omega + g theta_R + c p_0^2,
//   T = t . p + s w_R + u Omega + r theta_R^2.
class PolynomialRing final : public Bearing {
 public:
  PolynomialRing() : Bearing("poly") {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {  // fixed, full, non-symmetric entries
        a_mat_(i, j) = 1e7 * std::cos(1.0 + 3 * i + 7 * j);
        b_mat_(i, j) = 1e3 * std::sin(2.0 + 5 * i + 3 * j);
      }
    }
    a_ = Eigen::Vector4d(1e-3, -2e-3, 3e-3, 4e-3);
    b_ = Eigen::Vector4d(-5e-3, 6e-3, 7e-3, -8e-3);
    t_ = Eigen::Vector4d(10, -20, 30, 40);
    g_ = Eigen::Vector4d(0.5, -0.25, 2.0, 1.0);
  }
  int num_positions() const override { return 4; }
  bool has_ring() const override { return true; }
  bool loads_depend_on_ring_angle() const override { return true; }  // g_ below
  std::vector<double> clearances() const override { return {12.5e-6, 35e-6}; }
  std::unique_ptr<BearingWorkspace> make_workspace() const override {
    return std::make_unique<EmptyWorkspace>();
  }
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace&) const override {
    BearingOutput out;
    const Eigen::Vector4d p = in.position, v = in.velocity;
    out.force =
        -a_mat_ * p - b_mat_ * v + a_ * in.ring_speed + b_ * in.shaft_speed + g_ * in.ring_angle;
    out.force(0) += 1e12 * p(0) * p(0);
    out.ring_torque = t_.dot(p) + 2e-6 * in.ring_speed - 3e-6 * in.shaft_speed +
                      5e-4 * in.ring_angle * in.ring_angle;
    return out;
  }
  Eigen::Matrix4d a_mat_, b_mat_;
  Eigen::Vector4d a_, b_, t_, g_;
};

TEST(BearingCoefficients, FiniteDifferencesOfALinearBearingGiveItsMatrices) {
  LinearBearingSpec spec;
  spec.stiffness << 2e7, 1e6, -3e6, 4e7;
  spec.damping << 3e3, 50, -40, 2e3;
  spec.speed_stiffness << 10, 20, -30, 40;
  const FiniteDifferenceLinear b(spec);
  BearingInput in;
  in.position.head<2>() << 5e-6, -3e-6;
  in.velocity.head<2>() << 1e-3, 2e-3;
  in.shaft_speed = 3000.0;
  auto ws = b.make_workspace();
  const BearingCoefficients fd = b.coefficients(in, *ws);
  const BearingCoefficients exact = b.linear().coefficients(in, *ws);
  // The force is linear: only roundoff, eps |F| / step ~ 1e-16 * 1e2 N / 2e-9 m = 5e-6 N/m
  // against 1e7 N/m, remains.
  EXPECT_TRUE(fd.stiffness.isApprox(exact.stiffness, 1e-9));
  EXPECT_TRUE(fd.damping.isApprox(exact.damping, 1e-9));
  EXPECT_EQ(fd.ring_speed.size(), 0);
  EXPECT_EQ(fd.ring_angle.size(), 0);
}

TEST(BearingCoefficients, RingBearingColumnsAndSigns) {
  const PolynomialRing b;
  BearingInput in;
  in.position << 2e-6, -1e-6, 4e-6, 3e-6;
  in.velocity << 1e-3, -2e-3, 5e-4, 1e-4;
  in.ring_speed = 400.0;
  in.ring_angle = 0.7;
  in.shaft_speed = 2000.0;
  auto ws = b.make_workspace();
  const BearingCoefficients c = b.coefficients(in, *ws);
  ASSERT_EQ(c.stiffness.rows(), 5);
  ASSERT_EQ(c.stiffness.cols(), 4);
  Eigen::Matrix<double, 5, 4> k = Eigen::Matrix<double, 5, 4>::Zero();
  k.topRows<4>() = b.a_mat_;
  k(0, 0) -= 2e12 * in.position(0);
  k.row(4) = -b.t_.transpose();
  Eigen::Matrix<double, 5, 4> d = Eigen::Matrix<double, 5, 4>::Zero();
  d.topRows<4>() = b.b_mat_;
  Eigen::Matrix<double, 5, 1> ring, angle;
  ring << -b.a_, -2e-6;
  angle << -b.g_, -2 * 5e-4 * in.ring_angle;
  EXPECT_TRUE(c.stiffness.isApprox(k, 1e-8));
  EXPECT_TRUE(c.damping.isApprox(d, 1e-8));
  EXPECT_TRUE(c.ring_speed.isApprox(ring, 1e-8));
  EXPECT_TRUE(c.ring_angle.isApprox(angle, 1e-8));
}

}  // namespace
}  // namespace whirl
