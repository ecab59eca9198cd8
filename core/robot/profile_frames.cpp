#include "core/robot/profile_frames.hpp"

#include <cmath>

namespace ppsbed::core::robot {
namespace {
namespace kin = kinematics;

// The link a frame is: its own link, or a new fixed link at the offset.
int frameLink(kin::RobotModel& m, const FrameSpec& f, const Eigen::Isometry3d& X_WR) {
  const bool world = f.link == "world" && !m.hasLink("world");
  if (!world && !f.has_offset) return m.linkIndex(f.link);
  const std::string name = "ppsbed:" + f.key;
  if (m.hasLink(name)) return m.linkIndex(name);
  return addFixedLink(m, world ? 0 : m.linkIndex(f.link), name,
                      world ? Eigen::Isometry3d(X_WR.inverse() * f.X_LF) : f.X_LF);
}

}  // namespace

int addFixedLink(kin::RobotModel& m, int parent, const std::string& name,
                 const Eigen::Isometry3d& X_PJ) {
  kin::Joint j;
  j.name = name + "_fixed_joint";
  j.type = kin::JointType::kFixed;
  j.parent_link = parent;
  j.child_link = static_cast<int>(m.links.size());
  j.X_PJ = X_PJ;
  kin::Link l;
  l.name = name;
  l.parent_joint = static_cast<int>(m.joints.size());
  m.links[parent].child_joints.push_back(l.parent_joint);
  m.links.push_back(l);
  m.joints.push_back(j);
  return j.child_link;
}

ProfileFrames addProfileFrames(kin::RobotModel& model, const RobotProfile& p,
                               const Eigen::Isometry3d& X_WR) {
  ProfileFrames f;
  for (int a = 0; a < 2; ++a) f.end_effector[a] = frameLink(model, p.arms[a].end_effector, X_WR);
  for (int c = 0; c < 2; ++c) f.camera[c] = frameLink(model, p.cameras[c], X_WR);
  for (int s = 0; s < kNumSkinParts; ++s) f.skin[s] = frameLink(model, p.skin[s].frame, X_WR);
  return f;
}

control::ArmSpec armSpec(const RobotProfile& p, control::Arm arm, const kin::RobotModel& model,
                         const ProfileFrames& frames) {
  const int a = arm == control::Arm::kLeft ? 0 : 1;
  control::ArmSpec s;
  s.base = p.arms[a].base;
  s.tip = model.links[frames.end_effector[a]].name;
  s.joints = p.arms[a].joints;
  s.forearm_frame = model.links[frames.skin[a == 0 ? 0 : 2]].name;
  setRoleLimits(p, s);
  return s;
}

void setRoleLimits(const RobotProfile& p, control::ArmSpec& s) {
  for (int k = 0; k < kArmJoints; ++k) {
    s.limits[k] = {std::nan(""), std::nan("")};
    for (const auto& [role, lim] : p.limits)
      if (role == kArmRoles[k]) s.limits[k] = lim;
  }
  s.shoulder_cables = p.shoulder_cables;
}

std::string jointOfRole(const RobotProfile& p, const std::string& role) {
  for (int k = 0; k < kHeadJoints; ++k)
    if (role == kHeadRoles[k]) return p.head_joints[k];
  for (int a = 0; a < 2; ++a) {
    const std::string pre = a == 0 ? "l_" : "r_";
    for (int k = 0; k < kArmJoints; ++k)
      if (role == (k < 3 ? "" : pre) + kArmRoles[k]) return p.arms[a].joints[k];
  }
  return "";
}

}  // namespace ppsbed::core::robot
