#pragma once
// A checked profile applied to its model: the frames the run uses as links, and the
// controller's ArmSpec.
//
// A profile frame with an offset (a camera 2 cm in front of an eye link, an end effector on
// the palm) becomes a link of its own, "ppsbed:<key>" (e.g. "ppsbed:cameras.left"), on a
// fixed joint from its link; a camera fixed in the world hangs on the root with
// X_RC = X_WR⁻¹ X_WC. Everything downstream (forward kinematics, the physics, chains) then
// treats it as any named frame of the URDF. A frame without an offset is its link: a profile
// whose frames are all URDF links leaves the model untouched.
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/control/controller.hpp"
#include "core/kinematics/robot_model.hpp"
#include "core/robot/profile.hpp"

namespace ppsbed::core::robot {

// Link indices (in the model after addProfileFrames) of the profile's frames.
struct ProfileFrames {
  std::array<int, 2> end_effector{};      // left, right
  std::array<int, 2> camera{};            // left, right
  std::array<int, kNumSkinParts> skin{};  // core::SkinPart order
};

// Adds link `name` fixed to link `parent` at X_PJ (and its joint "<name>_fixed_joint");
// returns the new link's index.
int addFixedLink(kinematics::RobotModel& m, int parent, const std::string& name,
                 const Eigen::Isometry3d& X_PJ);

// Adds the frames with offsets as links (see above) and returns every frame's link. The
// profile must fit the model (requireProfileFits).
ProfileFrames addProfileFrames(kinematics::RobotModel& model, const RobotProfile& profile,
                               const Eigen::Isometry3d& X_WR);

// The controller's view of one arm, with the frames of addProfileFrames().
control::ArmSpec armSpec(const RobotProfile& profile, control::Arm arm,
                         const kinematics::RobotModel& model, const ProfileFrames& frames);

// Sets the spec's joint limits from the profile's `limits` by role (NaN where it gives none)
// and its shoulder cables: what both arm specs take from the profile.
void setRoleLimits(const RobotProfile& profile, control::ArmSpec& spec);

// The URDF joint a role plays (arm roles as "l_shoulder_pitch", "torso_yaw"; head roles as
// in kHeadRoles), or "" when the profile names no joint for it.
std::string jointOfRole(const RobotProfile& profile, const std::string& role);

}  // namespace ppsbed::core::robot
