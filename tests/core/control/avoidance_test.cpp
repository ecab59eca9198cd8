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
  reshapeVelocityBounds(J, nrm, a, 1.0, {AvoidanceLaw::kNormalized, V, 0.0}, affected, nlo, nhi, lo,
                        hi, s);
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
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 1.0,
                        {AvoidanceLaw::kNormalized, 0.1, 0.0}, affected, nlo, nhi, lo, hi, s);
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
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 1.0,
                        {AvoidanceLaw::kNormalized, 100.0, 0.0}, affected, nlo, nhi, lo, hi, s);
  EXPECT_DOUBLE_EQ(s[0], -0.4);
  EXPECT_DOUBLE_EQ(hi[0], -0.4);
  EXPECT_LE(lo[0], hi[0]);
  // rho damps the scale: ‖v‖ = 1, rho = 1 halves s.
  lo = nlo;
  hi = nhi;
  reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, 1.0,
                        {AvoidanceLaw::kNormalized, 0.1, 1.0}, affected, nlo, nhi, lo, hi, s);
  EXPECT_NEAR(s[0], -0.05, 1e-15);
}

TEST(Avoidance, ThePapersLawIsMinusJTransposeNTimesGainAndActivation) {
  // s = −J_Cᵀ n_C V_C a, with no normalisation: check it entry by entry.
  Matrix3Xn J(3, 3);
  J << 0.2, -0.1, 0.05, 0.3, 0.0, -0.2, -0.1, 0.4, 0.1;
  const Eigen::Vector3d nrm = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  std::array<bool, kMaxVars> affected{true, true, true};
  VecN nlo = VecN::Constant(3, -10.0), nhi = VecN::Constant(3, 10.0), lo = nlo, hi = nhi, s;
  const double V = 0.8, a = 1.6;  // a boosted part (valence +1) is not capped here
  reshapeVelocityBounds(J, nrm, a, 1.0, {AvoidanceLaw::kPaper, V, 0.02}, affected, nlo, nhi, lo, hi,
                        s);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(s[j], -J.col(j).dot(nrm) * V * a, 1e-15) << j;
}

TEST(Avoidance, TheRampMovesTheBoundContinuouslyFromNominalToTheLaw) {
  Matrix3Xn J = Matrix3Xn::Zero(3, 1);
  J(0, 0) = 1.0;
  std::array<bool, kMaxVars> affected{true};
  const VecN nlo = VecN::Constant(1, -0.4), nhi = VecN::Constant(1, 0.4);
  const AvoidanceTerms terms{AvoidanceLaw::kNormalized, 0.1, 0.0};
  for (double r : {0.0, 0.25, 0.5, 1.0}) {
    VecN lo = nlo, hi = nhi, s;
    reshapeVelocityBounds(J, Eigen::Vector3d::UnitX(), 1.0, r, terms, affected, nlo, nhi, lo, hi,
                          s);
    EXPECT_NEAR(s[0], -0.1, 1e-15);
    // The upper bound slides from +0.4 (r = 0: nominal) to s = −0.1 (r = 1: the paper's).
    EXPECT_NEAR(hi[0], 0.4 + r * (-0.1 - 0.4), 1e-15) << r;
    EXPECT_DOUBLE_EQ(lo[0], -0.4);
  }
  // The other direction: a threat along −x pushes the joint positive; the lower bound slides.
  VecN lo = nlo, hi = nhi, s;
  reshapeVelocityBounds(J, -Eigen::Vector3d::UnitX(), 1.0, 0.5, terms, affected, nlo, nhi, lo, hi,
                        s);
  EXPECT_NEAR(lo[0], -0.4 + 0.5 * (0.1 + 0.4), 1e-15);
  EXPECT_DOUBLE_EQ(hi[0], 0.4);
}

// The sign hold: s_j turning over for a few periods keeps the old direction's bound (fading
// by `down` per period); a lasting turn lets the old bound fade out completely first, then
// raises the new one by `up` per period. Reference: the bound's value period by period.
TEST(Avoidance, TheSignHoldKeepsAJointsDirectionThroughABriefTurn) {
  Matrix3Xn J = Matrix3Xn::Zero(3, 1);
  J(0, 0) = 1.0;
  std::array<bool, kMaxVars> affected{true};
  const VecN nlo = VecN::Constant(1, -0.4), nhi = VecN::Constant(1, 0.4);
  const AvoidanceTerms terms{AvoidanceLaw::kNormalized, 0.1, 0.0};
  SignHold hold;
  hold.up = 0.2;
  hold.down = 0.25;
  auto period = [&](const Eigen::Vector3d& n) {
    VecN lo = nlo, hi = nhi, s;
    reshapeVelocityBounds(J, n, 1.0, 1.0, terms, affected, nlo, nhi, lo, hi, s, &hold);
    return std::pair{lo[0], hi[0]};
  };
  const Eigen::Vector3d toward = Eigen::Vector3d::UnitX(), away = -Eigen::Vector3d::UnitX();
  // Engaged: s = −0.1, the upper bound at s (the paper's rule, no hold factor yet).
  EXPECT_NEAR(period(toward).second, -0.1, 1e-15);
  // Two periods of the opposite sign: the upper bound stays, its factor 0.75, then 0.5.
  for (double f : {0.75, 0.5}) {
    const auto [lo, hi] = period(away);
    EXPECT_DOUBLE_EQ(lo, -0.4) << "the new direction waits";
    EXPECT_NEAR(hi, 0.4 + f * (-0.1 - 0.4), 1e-15);
  }
  // Back: it rises again by 0.2 a period, to 1.
  EXPECT_NEAR(period(toward).second, 0.4 + 0.7 * (-0.1 - 0.4), 1e-15);
  EXPECT_NEAR(period(toward).second, 0.4 + 0.9 * (-0.1 - 0.4), 1e-15);
  EXPECT_NEAR(period(toward).second, -0.1, 1e-15);
  // A lasting turn: 0.75, 0.5, 0.25, 0 (released: the new direction taken, at factor 0), then
  // the lower bound rises 0.2, 0.4, ...
  for (double f : {0.75, 0.5, 0.25}) EXPECT_NEAR(period(away).second, 0.4 - f * 0.5, 1e-15);
  const auto [lo0, hi0] = period(away);
  EXPECT_DOUBLE_EQ(hi0, 0.4);
  EXPECT_DOUBLE_EQ(lo0, -0.4);
  for (double f : {0.2, 0.4}) {
    const auto [lo, hi] = period(away);
    EXPECT_NEAR(lo, -0.4 + f * (0.1 + 0.4), 1e-15);
    EXPECT_DOUBLE_EQ(hi, 0.4);
  }
  // Released (the part's ramp at 0): the next engagement starts fresh in either direction.
  hold.reset();
  EXPECT_NEAR(period(toward).second, -0.1, 1e-15);
}

}  // namespace
}  // namespace ppsbed::core::control
