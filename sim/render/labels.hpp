#pragma once
// The label codes of the label pass (StereoFrame::labels_left, CV_16U): which thing each
// pixel shows. One table for the whole project; sim/render/README.md repeats it.
//
//   0            nothing (background: no geometry along the ray)
//   1 … 99       environment: kLabelFloor, kLabelWall, kLabelTable, kLabelCeiling
//   100 + p      the human's body segment p = core::HumanPart (100 head … 112 r_shank)
//   200 + g      the robot's link group g = RobotLinkGroup (200 torso … 207 r_hand)
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/msg/body.hpp"

namespace ppsbed::sim::render {

inline constexpr std::uint16_t kLabelNothing = 0;
inline constexpr std::uint16_t kLabelFloor = 1;
inline constexpr std::uint16_t kLabelWall = 2;
inline constexpr std::uint16_t kLabelTable = 3;
inline constexpr std::uint16_t kLabelCeiling = 4;
inline constexpr std::uint16_t kLabelHumanBase = 100;
inline constexpr std::uint16_t kLabelRobotBase = 200;

// Robot links grouped the way clearance and the PPS talk about them.
enum class RobotLinkGroup : int {
  kTorso = 0,     // root_link, torso_1, torso_2, chest
  kHead,          // neck_1, neck_2, head, eyes_tilt_link, l_eye, r_eye (+ camera frames)
  kLeftUpperArm,  // l_shoulder_1/2/3, l_upper_arm, l_elbow_1
  kLeftForearm,   // l_forearm, l_wrist_1, l_forearm_skin
  kLeftHand,      // l_hand, l_palm, l_hand_ee
  kRightUpperArm,
  kRightForearm,
  kRightHand,
};
inline constexpr int kNumRobotLinkGroups = 8;
inline constexpr std::string_view kRobotLinkGroupNames[kNumRobotLinkGroups] = {
    "torso", "head", "l_upper_arm", "l_forearm", "l_hand", "r_upper_arm", "r_forearm", "r_hand"};

// The group of a URDF link of the iCub upper body, by its name; links of other robots
// (no l_/r_ arm name, no head name) fall into kTorso.
RobotLinkGroup robotLinkGroup(std::string_view link_name);

constexpr std::uint16_t humanLabel(core::HumanPart p) {
  return static_cast<std::uint16_t>(kLabelHumanBase + static_cast<int>(p));
}
constexpr std::uint16_t robotLabel(RobotLinkGroup g) {
  return static_cast<std::uint16_t>(kLabelRobotBase + static_cast<int>(g));
}
constexpr bool isHumanLabel(std::uint16_t l) {
  return l >= kLabelHumanBase && l < kLabelHumanBase + core::kNumHumanParts;
}
constexpr bool isRobotLabel(std::uint16_t l) {
  return l >= kLabelRobotBase && l < kLabelRobotBase + kNumRobotLinkGroups;
}
constexpr bool isEnvironmentLabel(std::uint16_t l) { return l >= 1 && l < kLabelHumanBase; }

// A readable name of a label ("floor", "human:l_hand", "robot:r_forearm", "nothing");
// nullopt for codes outside the table.
std::optional<std::string> labelName(std::uint16_t label);

}  // namespace ppsbed::sim::render
