#include "sim/render/labels.hpp"

#include <string>

namespace ppsbed::sim::render {

RobotLinkGroup robotLinkGroup(std::string_view n) {
  const auto has = [&](std::string_view s) { return n.find(s) != std::string_view::npos; };
  const bool left = n.starts_with("l_");
  const bool right = n.starts_with("r_");
  if (left || right) {
    if (has("eye")) return RobotLinkGroup::kHead;
    const auto side = [&](RobotLinkGroup l, RobotLinkGroup r) { return left ? l : r; };
    if (has("shoulder") || has("upper_arm") || has("elbow")) {
      return side(RobotLinkGroup::kLeftUpperArm, RobotLinkGroup::kRightUpperArm);
    }
    if (has("forearm") || has("wrist")) {
      return side(RobotLinkGroup::kLeftForearm, RobotLinkGroup::kRightForearm);
    }
    if (has("hand") || has("palm") || has("finger") || has("thumb")) {
      return side(RobotLinkGroup::kLeftHand, RobotLinkGroup::kRightHand);
    }
  }
  if (has("neck") || has("head") || has("eye")) return RobotLinkGroup::kHead;
  return RobotLinkGroup::kTorso;
}

std::optional<std::string> labelName(std::uint16_t l) {
  if (l == kLabelNothing) return "nothing";
  if (l == kLabelFloor) return "floor";
  if (l == kLabelWall) return "wall";
  if (l == kLabelTable) return "table";
  if (l == kLabelCeiling) return "ceiling";
  if (isHumanLabel(l)) {
    return "human:" + std::string(core::kHumanPartNames[l - kLabelHumanBase]);
  }
  if (isRobotLabel(l)) return "robot:" + std::string(kRobotLinkGroupNames[l - kLabelRobotBase]);
  return std::nullopt;
}

}  // namespace ppsbed::sim::render
