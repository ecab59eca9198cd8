#include "core/robot/profile_apply.hpp"

#include <cmath>
#include <map>

#include "core/robot/profile_check.hpp"
#include "core/robot/profile_frames.hpp"

namespace ppsbed::core::robot {
namespace {
namespace kin = kinematics;

[[noreturn]] void clash(const RobotProfile& p, const kin::RobotModel& m, const std::string& what) {
  throw config::ConfigError("robot profile " + p.file + " on " + m.source + ": " + what);
}

// URDF joint name → role name, for every joint the profile names.
std::map<std::string, std::string> jointRoles(const RobotProfile& p, const kin::RobotModel& m) {
  std::map<std::string, std::string> roles;
  auto add = [&](const std::string& joint, const std::string& role, const std::string& key) {
    if (joint.empty()) return;
    const auto [it, fresh] = roles.emplace(joint, role);
    if (!fresh && it->second != role)
      clash(p, m,
            "key '" + key + "': joint '" + joint + "' already plays '" + it->second +
                "' (expected one role per joint)");
  };
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < kArmJoints; ++k)
      add(p.arms[a].joints[k], (k < 3 ? "" : std::string(a == 0 ? "l_" : "r_")) + kArmRoles[k],
          fmt::format("arms.{}.joints.{}", a == 0 ? "left" : "right", k));
  for (int k = 0; k < kHeadJoints; ++k)
    add(p.head_joints[k], kHeadRoles[k], std::string("head.joints.") + kHeadRoles[k]);
  for (int k = 0; k < 3; ++k)
    if (p.arms[0].joints[k] != p.arms[1].joints[k])
      clash(p, m,
            fmt::format("key 'arms.right.joints.{}': the torso joint '{}' differs from "
                        "the left arm's '{}' (expected the same torso)",
                        k, p.arms[1].joints[k], p.arms[0].joints[k]));
  return roles;
}

void renameJoints(kin::RobotModel& m, const RobotProfile& p) {
  const auto roles = jointRoles(p, m);
  for (const kin::Joint& j : m.joints) {
    if (roles.count(j.name) > 0) continue;  // renamed itself
    for (const auto& [joint, role] : roles)
      if (j.name == role && joint != role)
        clash(p, m,
              "the URDF's joint '" + j.name +
                  "' has the name of the role that the "
                  "profile gives to joint '" +
                  joint + "' (rename one of them)");
  }
  for (kin::Joint& j : m.joints)
    if (const auto it = roles.find(j.name); it != roles.end()) j.name = it->second;
}

// The frame `f` as the link named `role`.
void roleFrame(kin::RobotModel& m, const RobotProfile& p, const FrameSpec& f,
               const std::string& role, const Eigen::Isometry3d& X_WR) {
  const bool world = f.link == "world" && !m.hasLink("world");
  if (!world && !f.has_offset && f.link == role) return;
  if (m.hasLink(role))
    clash(p, m,
          "key '" + f.key + "': the URDF's link '" + role +
              "' has the name of this "
              "frame's role but is not the profile's frame (rename it or point the key at it)");
  addFixedLink(m, world ? 0 : m.linkIndex(f.link), role,
               world ? Eigen::Isometry3d(X_WR.inverse() * f.X_LF) : f.X_LF);
}

}  // namespace

void applyProfile(kin::RobotModel& model, const RobotProfile& p, const Eigen::Isometry3d& X_WR) {
  requireProfileFits(p, model);
  renameJoints(model, p);
  if (model.links[0].name != "root_link") {
    if (model.hasLink("root_link"))
      clash(p, model,
            "the URDF's link 'root_link' is not its root '" + model.links[0].name +
                "' (expected the root to be root_link or no link of that name)");
    model.links[0].name = "root_link";
  }
  RobotProfile q = p;  // the frames on a renamed root (the check found every other link)
  for (FrameSpec* f :
       {&q.arms[0].end_effector, &q.arms[1].end_effector, &q.cameras[0], &q.cameras[1],
        &q.skin[0].frame, &q.skin[1].frame, &q.skin[2].frame, &q.skin[3].frame})
    if (!model.hasLink(f->link) && f->link != "world") f->link = "root_link";
  roleFrame(model, q, q.arms[0].end_effector, "l_hand_ee", X_WR);
  roleFrame(model, q, q.arms[1].end_effector, "r_hand_ee", X_WR);
  roleFrame(model, q, q.cameras[0], "l_eye_camera", X_WR);
  roleFrame(model, q, q.cameras[1], "r_eye_camera", X_WR);
  for (int s = 0; s < kNumSkinParts; ++s)
    roleFrame(model, q, q.skin[s].frame, std::string(kSkinPartFrames[s]), X_WR);
}

control::ArmSpec roleArmSpec(const RobotProfile& p, control::Arm arm) {
  // The chain is cut from the root; the profile's base hangs on it by fixed joints (checked).
  control::ArmSpec s = control::ArmSpec::icub(arm);
  setRoleLimits(p, s);
  return s;
}

}  // namespace ppsbed::core::robot
