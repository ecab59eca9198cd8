// Clearance with the iCub URDF's collision shapes and the procedural mannequin, against
// closed-form distances: point to box, cylinder and sphere, minimised along each capsule's
// segment (the distance to a convex set is convex along a line), less the capsule's radius.
#include <gtest/gtest.h>

#include <limits>

#include "core/kinematics/robot_model.hpp"
#include "sim/clearance/clearance.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"

namespace ppsbed::sim::clearance {
namespace {
using core::kinematics::GeometryType;

// Signed distance from p (in the shape's frame G) to a URDF primitive.
double pointShapeDistance(const Eigen::Vector3d& p, GeometryType type,
                          const Eigen::Vector3d& size) {
  switch (type) {
    case GeometryType::kSphere:
      return p.norm() - size.x();
    case GeometryType::kBox: {
      const Eigen::Vector3d q = p.cwiseAbs() - 0.5 * size;  // > 0: outside along that axis
      if ((q.array() <= 0).all()) return q.maxCoeff();      // inside: to the nearest face
      return q.cwiseMax(0.0).norm();
    }
    case GeometryType::kCylinder: {  // (r, r, length) along z
      const double radial = std::hypot(p.x(), p.y()) - size.x();
      const double axial = std::abs(p.z()) - 0.5 * size.z();
      if (radial <= 0 && axial <= 0) return std::max(radial, axial);
      return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
    }
    case GeometryType::kMesh:
      break;
  }
  ADD_FAILURE() << "unexpected mesh shape";
  return std::numeric_limits<double>::infinity();
}

// Distance between a capsule (segment [a, b] in W, radius r) and a primitive at X_WG:
// a ternary search for the segment point nearest the shape.
double capsuleShapeDistance(const human::Capsule& c, const Eigen::Isometry3d& X_WG,
                            GeometryType type, const Eigen::Vector3d& size) {
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  auto f = [&](double s) {
    return pointShapeDistance(X_GW * (c.p_Wa + s * (c.p_Wb - c.p_Wa)), type, size);
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))}) - c.radius;
}

TEST(RobotClearance, IcubAgainstTheMannequin) {
  const auto robot = core::kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                                    "/models/icub/icub_upper_body.urdf");
  ClearanceProbe probe(robot);
  ASSERT_FALSE(probe.shapes().empty());
  // Every robot part has geometry.
  for (int r = 0; r < kNumRobotParts; ++r) {
    bool found = false;
    for (const auto& sh : probe.shapes()) found = found || static_cast<int>(sh.part) == r;
    EXPECT_TRUE(found) << kRobotPartNames[r];
  }
  std::vector<Eigen::Isometry3d> X_RL, X_WL;
  core::kinematics::linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
  for (const auto& X : X_RL) X_WL.push_back(human::defaultX_WR() * X);
  human::Mannequin m = human::Mannequin::procedural(1.75);
  human::HumanPose pose;
  pose.X_WH.translation() = Eigen::Vector3d(-0.75, 0, 0);
  m.setPose(pose);
  probe.update(0.0, X_WL, m.capsules_W());
  ASSERT_TRUE(probe.minimum().valid);
  // The reference: every URDF collision primitive against every capsule, per part pair.
  std::vector<double> expected(kNumRobotParts * core::kNumHumanParts,
                               std::numeric_limits<double>::infinity());
  int primitives = 0;
  for (std::size_t l = 0; l < robot.links.size(); ++l) {
    const auto part = robotPartOfLink(robot.links[l].name);
    if (!part) continue;
    for (const auto& g : robot.links[l].collisions) {
      ++primitives;
      for (int h = 0; h < core::kNumHumanParts; ++h) {
        double& e = expected[static_cast<int>(*part) * core::kNumHumanParts + h];
        e = std::min(e, capsuleShapeDistance(m.capsules_W()[h], X_WL[l] * g.X_LG, g.type, g.size));
      }
    }
  }
  EXPECT_EQ(primitives, static_cast<int>(probe.shapes().size()));
  double expected_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumRobotParts * core::kNumHumanParts; ++i) {
    const auto& s = probe.samples()[i];
    ASSERT_TRUE(s.valid) << i;
    EXPECT_NEAR(s.distance, expected[i], 1e-5) << kRobotPartNames[i / core::kNumHumanParts] << "/"
                                               << core::kHumanPartNames[i % core::kNumHumanParts];
    expected_min = std::min(expected_min, expected[i]);
  }
  EXPECT_NEAR(probe.minimum().distance, expected_min, 1e-5);
  EXPECT_GT(expected_min, 0.2);  // a person 0.75 m away does not touch the robot
  // Each valid sample's witness points are `distance` apart.
  for (const auto& s : probe.samples())
    if (s.valid) {
      EXPECT_NEAR((s.p_W_robot - s.p_W_human).norm(), std::abs(s.distance), 1e-5);
    }
  // Put the human's left hand capsule through the robot's left hand: penetration.
  const int l_hand = robot.linkIndex("l_hand");
  auto caps = m.capsules_W();
  const Eigen::Vector3d c = X_WL[l_hand].translation();
  caps[static_cast<int>(core::HumanPart::kLeftHand)] = {c - Eigen::Vector3d(0.03, 0, 0),
                                                        c + Eigen::Vector3d(0.03, 0, 0), 0.03};
  probe.update(0.02, X_WL, caps);
  const auto& s = probe.sample(RobotPart::kLeftHand, core::HumanPart::kLeftHand);
  ASSERT_TRUE(s.valid);
  EXPECT_LT(s.distance, 0.0);
}

}  // namespace
}  // namespace ppsbed::sim::clearance
