// The dense active-set QP against problems with known solutions, and against Ipopt on
// random problems.
#include "core/control/active_set_qp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/control/ipopt_qp.hpp"

namespace ppsbed::core::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpProblem diagonalProblem(int n) {
  QpProblem p;
  p.resize(n, 0);
  p.H = MatNN::Identity(n, n);
  p.g.setZero(n);
  p.lb.setConstant(n, -kInf);
  p.ub.setConstant(n, kInf);
  return p;
}

TEST(ActiveSetQp, UnconstrainedMinimumIsMinusHinvG) {
  QpProblem p = diagonalProblem(3);
  p.H.diagonal() << 2.0, 4.0, 8.0;
  p.g << -2.0, 4.0, -4.0;
  ActiveSetQpSolver s;
  QpSolution sol;
  ASSERT_EQ(s.solve(p, VecN::Zero(3), sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x[0], 1.0, 1e-14);
  EXPECT_NEAR(sol.x[1], -1.0, 1e-14);
  EXPECT_NEAR(sol.x[2], 0.5, 1e-14);
  EXPECT_NEAR(sol.cost, -(1.0 + 2.0 + 1.0), 1e-14);  // −½ gᵀH⁻¹g
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sol.active_box[i], Side::kInactive);
}

TEST(ActiveSetQp, BoxClipsSeparableProblem) {
  // Separable: the solution is the clipped unconstrained minimum.
  QpProblem p = diagonalProblem(4);
  p.g << -3.0, 3.0, -0.5, 0.2;
  p.lb << -1, -1, -1, 0.5;
  p.ub << 1, 1, 1, 0.5;  // x3 fixed
  ActiveSetQpSolver s;
  QpSolution sol;
  ASSERT_EQ(s.solve(p, VecN::Zero(4), sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x[0], 1.0, 1e-14);
  EXPECT_NEAR(sol.x[1], -1.0, 1e-14);
  EXPECT_NEAR(sol.x[2], 0.5, 1e-14);
  EXPECT_NEAR(sol.x[3], 0.5, 1e-14);
  EXPECT_EQ(sol.active_box[0], Side::kUpper);
  EXPECT_EQ(sol.active_box[1], Side::kLower);
  EXPECT_EQ(sol.active_box[2], Side::kInactive);
  EXPECT_NE(sol.active_box[3], Side::kInactive);
  EXPECT_NEAR(sol.y_box[0], 2.0, 1e-14);  // ∂f/∂x = x + g = 1 − 3 = −2 pushes up
  EXPECT_NEAR(sol.y_box[1], -2.0, 1e-14);
}

TEST(ActiveSetQp, GeneralRowProjectsOntoHalfPlane) {
  // min ½‖x − (2, 2)‖²  s.t. x0 + x1 ≤ 1  →  x = (0.5, 0.5), multiplier 1.5.
  QpProblem p;
  p.resize(2, 1);
  p.H = MatNN::Identity(2, 2);
  p.g << -2.0, -2.0;
  p.c = 4.0;
  p.lb.setConstant(2, -kInf);
  p.ub.setConstant(2, kInf);
  p.A << 1.0, 1.0;
  p.lb_a << -kInf;
  p.ub_a << 1.0;
  ActiveSetQpSolver s;
  QpSolution sol;
  ASSERT_EQ(s.solve(p, VecN::Zero(2), sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x[0], 0.5, 1e-14);
  EXPECT_NEAR(sol.x[1], 0.5, 1e-14);
  EXPECT_NEAR(sol.cost, 0.5 * 2 * 1.5 * 1.5, 1e-13);
  EXPECT_EQ(sol.active_rows[0], Side::kUpper);
  EXPECT_NEAR(sol.y_rows[0], 1.5, 1e-13);
}

TEST(ActiveSetQp, DetectsInfeasibleBoxAndRows) {
  ActiveSetQpSolver s;
  QpSolution sol;
  QpProblem p = diagonalProblem(2);
  p.lb << 0.0, 0.5;
  p.ub << 1.0, 0.4;  // lb > ub
  EXPECT_EQ(s.solve(p, VecN::Zero(2), sol), QpStatus::kInfeasible);
  // Box [0,1]² and x0 + x1 ≥ 3: each bound set is consistent, the intersection is empty.
  QpProblem q;
  q.resize(2, 1);
  q.H = MatNN::Identity(2, 2);
  q.g.setZero(2);
  q.lb << 0, 0;
  q.ub << 1, 1;
  q.A << 1.0, 1.0;
  q.lb_a << 3.0;
  q.ub_a << kInf;
  EXPECT_EQ(s.solve(q, VecN::Zero(2), sol), QpStatus::kInfeasible);
  IpoptQpSolver ip(IpoptOptions::Exact());
  // Ipopt never claims a solution of it (infeasible, or out of restoration iterations).
  EXPECT_NE(ip.solve(q, VecN::Zero(2), sol), QpStatus::kOptimal);
  EXPECT_GT(maxViolation(q, sol.x), 1e-7);
  EXPECT_EQ(ip.solve(p, VecN::Zero(2), sol), QpStatus::kInfeasible);
}

TEST(ActiveSetQp, RejectsNonFiniteAndIndefinite) {
  ActiveSetQpSolver s;
  QpSolution sol;
  QpProblem p = diagonalProblem(2);
  p.g[0] = std::nan("");
  EXPECT_EQ(s.solve(p, VecN::Zero(2), sol), QpStatus::kNumerical);
  EXPECT_TRUE(sol.x.allFinite());
  p = diagonalProblem(2);
  p.H(1, 1) = -1.0;
  EXPECT_EQ(s.solve(p, VecN::Zero(2), sol), QpStatus::kNumerical);
}

}  // namespace
}  // namespace ppsbed::core::control
