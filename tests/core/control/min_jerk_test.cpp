// The minimum-jerk filter against the closed-form minimum-jerk move and a numerical
// integration of its continuous-time equation.
#include "core/control/min_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppsbed::core::control {
namespace {

TEST(MinJerkFilter, FirstStepFollowsTheMinimumJerkPolynomial) {
  // From rest at 0 towards h: the first step lands on h (10 s³ − 15 s⁴ + 6 s⁵), s = dt/T.
  const double dt = 0.02, T = 1.0, h = 0.3;
  MinJerkFilter f(1, dt, T);
  f.reset(VecN::Zero(1));
  VecN u(1);
  u << h;
  f.step(u);
  const double s = dt / T;
  const double p = h * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
  const double v = h * (30 * std::pow(s, 2) - 60 * std::pow(s, 3) + 30 * std::pow(s, 4)) / T;
  const double a = h * (60 * s - 180 * std::pow(s, 2) + 120 * std::pow(s, 3)) / (T * T);
  EXPECT_NEAR(f.position()[0], p, 1e-15);
  EXPECT_NEAR(f.velocity()[0], v, 1e-14);
  EXPECT_NEAR(f.acceleration()[0], a, 1e-13);
}

// RK4 on p⃛ = 60 (u − p)/T³ − 36 ṗ/T² − 9 p̈/T, the filter's dt → 0 limit.
Eigen::Vector3d rk4(Eigen::Vector3d x, double u, double T, double t_end, double h) {
  auto f = [&](const Eigen::Vector3d& s) {
    return Eigen::Vector3d(s[1], s[2],
                           60 * (u - s[0]) / (T * T * T) - 36 * s[1] / (T * T) - 9 * s[2] / T);
  };
  for (double t = 0; t < t_end - 1e-12; t += h) {
    const Eigen::Vector3d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                          k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(MinJerkFilter, StepResponseMatchesContinuousSystemAndSettles) {
  const double T = 1.0, u = 1.0;
  VecN uu(1);
  uu << u;
  // Small dt: the filter approaches the continuous system.
  MinJerkFilter fine(1, 0.001, T);
  fine.reset(VecN::Zero(1));
  for (int i = 0; i < 1000; ++i) fine.step(uu);
  const Eigen::Vector3d ref = rk4(Eigen::Vector3d::Zero(), u, T, 1.0, 1e-4);
  EXPECT_NEAR(fine.position()[0], ref[0], 2e-3);
  EXPECT_NEAR(fine.velocity()[0], ref[1], 5e-3);
  // The controller's dt: reaches 90 % at ≈ T, peaks 1.6 % above the target (the complex
  // pole pair −2.68 ± 3.05i /T of s³ + 9s²/T + 36s/T² + 60/T³), then settles.
  MinJerkFilter f(1, 0.02, T);
  f.reset(VecN::Zero(1));
  double peak = 0.0, t90 = -1.0;
  for (int i = 1; i <= 500; ++i) {
    f.step(uu);
    const double p = f.position()[0];
    peak = std::max(peak, p);
    if (t90 < 0 && p > 0.9 * u) t90 = i * 0.02;
  }
  EXPECT_GT(t90, 0.95 * T);
  EXPECT_LT(t90, 1.05 * T);
  EXPECT_GT(peak, 1.010 * u);
  EXPECT_LT(peak, 1.020 * u);
  EXPECT_NEAR(f.position()[0], u, 1e-3);
}

TEST(MinJerkFilter, ChannelsAreIndependent) {
  MinJerkFilter f(3, 0.02, 0.5);
  VecN p0(3), u(3);
  p0 << 1, 2, 3;
  u << 1, 0, 5;
  f.reset(p0);
  for (int i = 0; i < 10; ++i) f.step(u);
  EXPECT_DOUBLE_EQ(f.position()[0], 1.0);
  EXPECT_LT(f.position()[1], 2.0);
  EXPECT_GT(f.position()[2], 3.0);
  // Linearity: channel 2 moved by +2 and channel 1 by −2 from their starts.
  EXPECT_NEAR(f.position()[2] - 3.0, -(f.position()[1] - 2.0), 1e-12);
}

}  // namespace
}  // namespace ppsbed::core::control
