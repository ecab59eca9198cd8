// Reference generators against their closed forms.
#include "core/control/reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppsbed::core::control {
namespace {

TEST(Reference, CircleIsInTheYZPlaneAboutTheStartPoint) {
  ReferenceParams p;
  p.kind = ReferenceKind::kCircle;
  p.circle_radius = 0.08;
  p.circle_frequency = 0.27;
  ReferenceGenerator g(p);
  const Eigen::Vector3d c(-0.3, -0.15, 0.1);
  g.start(2.0, c);
  for (double tau : {0.0, 0.3, 1.1, 3.7}) {
    const Eigen::Vector3d x = g.target(2.0 + tau);
    const double ph = 2 * M_PI * 0.27 * tau;
    EXPECT_NEAR(x.x(), c.x(), 1e-15);
    EXPECT_NEAR(x.y(), c.y() + 0.08 * std::cos(ph), 1e-15);
    EXPECT_NEAR(x.z(), c.z() + 0.08 * std::sin(ph), 1e-15);
  }
}

TEST(Reference, WaypointsSwitchAtTheirTimes) {
  ReferenceParams p;
  p.kind = ReferenceKind::kWaypoints;
  p.waypoints = {{0.5, Eigen::Vector3d(1, 0, 0)},
                 {1.0, Eigen::Vector3d(0, 1, 0)},
                 {2.0, Eigen::Vector3d(0, 0, 1)}};
  ReferenceGenerator g(p);
  g.start(10.0, Eigen::Vector3d::Zero());
  EXPECT_EQ(g.target(10.0), Eigen::Vector3d(1, 0, 0));  // before the first: the first
  EXPECT_EQ(g.target(10.99), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(g.target(11.0), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(g.target(15.0), Eigen::Vector3d(0, 0, 1));
}

TEST(Reference, StaticIsConstant) {
  ReferenceParams p;
  ReferenceGenerator g(p);
  g.start(0.0, Eigen::Vector3d::Zero());
  EXPECT_EQ(g.target(123.0), p.p_RD);
}

}  // namespace
}  // namespace ppsbed::core::control
