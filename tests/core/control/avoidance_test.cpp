// Bound reshaping of one control point, against hand-computed cases.
#include "core/control/avoidance.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ppsbed::core::control {
namespace {

TEST(Avoidance, MovesThePointAwayAtTheGainTimesActivation) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 0.1);
  const int n = 7;
  Matrix3Xn J(3, n);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) J(i, j) = g(rng);
  const Eigen::Vector3d nrm = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  std::array<bool, kMaxVars> affected{};
  affected.fill(true);
  VecN lo = VecN::Constant(n, -10.0), hi = VecN::Constant(n, 10.0), s;
  const VecN nlo = lo, nhi = hi;
  const double V = 0.05, a = 0.6;
  reshapeVelocityBounds(J, nrm, a, V, 0.0, affected, nlo, nhi, lo, hi, s);
  // Velocity of the point along −n when all joints move at s: exactly V·a (rho = 0).
  EXPECT_NEAR(-nrm.dot(J * s), V * a, 1e-12);
  // s is parallel to −Jᵀn (the paper's direction).
  const VecN d = -(J.transpose() * nrm);
  EXPECT_NEAR(s.normalized().dot(d.normalized()), 1.0, 1e-12);
  for (int j = 0; j < n; ++j) {
    if (s[j] > 0) {
      EXPECT_DOUBLE_EQ(lo[j], s[j]);
      EXPECT_DOUBLE_EQ(hi[j], 10.0);
    } else {
      EXPECT_DOUBLE_EQ(hi[j], s[j]);
      EXPECT_DOUBLE_EQ(lo[j], -10.0);
    }
  }
}

TEST(Avoidance, UnaffectedJointsKeepTheirBoundsAndSIsClipped) {
  // Point moved by joint 0 along x (1 m/rad), joint 1 along y, joint 2 also along x but
  // distal (not affected). Normal +x: joint 0 must move negatively.
  Matrix3Xn J = Matrix3Xn::Zero(3, 3);
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  J(0, 2) = 1.0;
  std::array<bool, kMaxVars> affected{true, true, false};
  VecN nlo = VecN::Constant(3, -0.4), nhi = VecN::Constant(3, 0.4);
  VecN lo = nlo, hi = nhi, s;
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 0.1, 0.0, affected, nlo, nhi, lo, hi, s);
  EXPECT_NEAR(s[0], -0.1, 1e-15);  // V·a/‖v‖² · (−v) with v = (1, 0)
  EXPECT_DOUBLE_EQ(hi[0], -0.1);
  EXPECT_DOUBLE_EQ(lo[0], -0.4);
  EXPECT_DOUBLE_EQ(s[1], 0.0);  // orthogonal joint: untouched
  EXPECT_DOUBLE_EQ(lo[1], -0.4);
  EXPECT_DOUBLE_EQ(hi[1], 0.4);
  EXPECT_DOUBLE_EQ(lo[2], -0.4);  // distal: untouched
  EXPECT_DOUBLE_EQ(hi[2], 0.4);
  // A huge gain is clipped to the nominal bound: the interval never empties.
  lo = nlo;
  hi = nhi;
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 100.0, 0.0, affected, nlo, nhi, lo, hi,
                        s);
  EXPECT_DOUBLE_EQ(s[0], -0.4);
  EXPECT_DOUBLE_EQ(hi[0], -0.4);
  EXPECT_LE(lo[0], hi[0]);
  // rho damps the scale: ‖v‖ = 1, rho = 1 halves s.
  lo = nlo;
  hi = nhi;
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 0.1, 1.0, affected, nlo, nhi, lo, hi, s);
  EXPECT_NEAR(s[0], -0.05, 1e-15);
}

}  // namespace
}  // namespace ppsbed::core::control
