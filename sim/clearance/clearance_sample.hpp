#pragma once
// One true clearance between a robot part and a human part, as the runner logs it.
// Plain values only (no Bullet types), frame W, metres.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "core/msg/body.hpp"

namespace ppsbed::sim::clearance {

// Robot parts: groups of URDF links (see clearance.hpp for the grouping rule).
enum class RobotPart : int {
  kLeftHand = 0,
  kLeftForearm,
  kLeftUpperArm,
  kRightHand,
  kRightForearm,
  kRightUpperArm,
  kTorso,
  kHead,
};
inline constexpr int kNumRobotParts = 8;
inline constexpr std::array<std::string_view, kNumRobotParts> kRobotPartNames = {
    "l_hand", "l_forearm", "l_upper_arm", "r_hand", "r_forearm", "r_upper_arm", "torso", "head"};
inline constexpr std::string_view robotPartName(RobotPart p) {
  return kRobotPartNames[static_cast<int>(p)];
}
std::optional<RobotPart> robotPartFromName(std::string_view name);

struct ClearanceSample {
  double t = 0.0;  // s, sim time of the poses
  RobotPart robot = RobotPart::kLeftHand;
  core::HumanPart human = core::HumanPart::kHead;
  double distance = 0.0;                                // m; negative = penetration depth
  Eigen::Vector3d p_W_robot = Eigen::Vector3d::Zero();  // witness point on the robot part
  Eigen::Vector3d p_W_human = Eigen::Vector3d::Zero();  // witness point on the human part
  bool valid = false;  // false: the robot part has no collision shape
};

}  // namespace ppsbed::sim::clearance
