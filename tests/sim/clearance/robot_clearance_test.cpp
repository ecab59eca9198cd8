// Clearance with the iCub URDF's collision shapes and the procedural mannequin.
#include <gtest/gtest.h>

#include "core/kinematics/robot_model.hpp"
#include "sim/clearance/clearance.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"

namespace ppsbed::sim::clearance {
namespace {

TEST(RobotClearance, IcubAgainstTheMannequin) {
  const auto robot = core::kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                                    "/models/icub/icub_upper_body.urdf");
  ClearanceProbe probe(robot);
  ASSERT_FALSE(probe.shapes().empty());
  EXPECT_EQ(probe.skipped(), 0);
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
  EXPECT_GT(probe.minimum().distance, 0.1);  // standing 0.75 m away
  EXPECT_LT(probe.minimum().distance, 0.75);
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
