#include "sim/render/labels.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace ppsbed::sim::render {
namespace {

TEST(Labels, EveryIcubLinkFallsIntoItsGroup) {
  const std::vector<std::pair<std::string, RobotLinkGroup>> expected = {
      {"root_link", RobotLinkGroup::kTorso},
      {"torso_1", RobotLinkGroup::kTorso},
      {"torso_2", RobotLinkGroup::kTorso},
      {"chest", RobotLinkGroup::kTorso},
      {"neck_1", RobotLinkGroup::kHead},
      {"neck_2", RobotLinkGroup::kHead},
      {"head", RobotLinkGroup::kHead},
      {"eyes_tilt_link", RobotLinkGroup::kHead},
      {"l_eye", RobotLinkGroup::kHead},
      {"r_eye_camera", RobotLinkGroup::kHead},
      {"l_shoulder_1", RobotLinkGroup::kLeftUpperArm},
      {"l_shoulder_3", RobotLinkGroup::kLeftUpperArm},
      {"l_upper_arm", RobotLinkGroup::kLeftUpperArm},
      {"l_elbow_1", RobotLinkGroup::kLeftUpperArm},
      {"l_forearm", RobotLinkGroup::kLeftForearm},
      {"l_wrist_1", RobotLinkGroup::kLeftForearm},
      {"l_forearm_skin", RobotLinkGroup::kLeftForearm},
      {"l_hand", RobotLinkGroup::kLeftHand},
      {"l_palm", RobotLinkGroup::kLeftHand},
      {"l_hand_ee", RobotLinkGroup::kLeftHand},
      {"r_shoulder_2", RobotLinkGroup::kRightUpperArm},
      {"r_upper_arm", RobotLinkGroup::kRightUpperArm},
      {"r_forearm", RobotLinkGroup::kRightForearm},
      {"r_wrist_1", RobotLinkGroup::kRightForearm},
      {"r_hand", RobotLinkGroup::kRightHand},
      {"r_palm", RobotLinkGroup::kRightHand},
  };
  for (const auto& [name, group] : expected) {
    EXPECT_EQ(static_cast<int>(robotLinkGroup(name)), static_cast<int>(group)) << name;
  }
}

TEST(Labels, CodesAreDisjointAndNamed) {
  std::set<std::uint16_t> codes = {kLabelNothing, kLabelFloor, kLabelWall, kLabelTable,
                                   kLabelCeiling};
  for (int p = 0; p < core::kNumHumanParts; ++p) {
    const auto l = humanLabel(static_cast<core::HumanPart>(p));
    EXPECT_TRUE(isHumanLabel(l));
    EXPECT_FALSE(isRobotLabel(l) || isEnvironmentLabel(l));
    EXPECT_EQ(*labelName(l), "human:" + std::string(core::kHumanPartNames[p]));
    codes.insert(l);
  }
  for (int g = 0; g < kNumRobotLinkGroups; ++g) {
    const auto l = robotLabel(static_cast<RobotLinkGroup>(g));
    EXPECT_TRUE(isRobotLabel(l));
    EXPECT_FALSE(isHumanLabel(l) || isEnvironmentLabel(l));
    codes.insert(l);
  }
  EXPECT_EQ(codes.size(), 5u + core::kNumHumanParts + kNumRobotLinkGroups);
  EXPECT_EQ(*labelName(kLabelTable), "table");
  EXPECT_EQ(*labelName(robotLabel(RobotLinkGroup::kRightForearm)), "robot:r_forearm");
  EXPECT_FALSE(labelName(150).has_value());
}

}  // namespace
}  // namespace ppsbed::sim::render
