#pragma once
// A robot profile: what ppsbed needs to know about a robot description beyond its URDF —
// which chain each arm's reaching controller drives, the end-effector frame, the eye cameras
// and the joints that move them, the skin parts and their taxels, and the controller's
// joint limits. One YAML file per robot (schema: robotProfileSchema(); `ppsbed model check
// --profile P URDF` checks a profile against a URDF, profile_check.hpp).
//
// The roles are the paper's iCub: two arms of 7 joints on a 3-joint torso (the controller's
// 10-joint chain), a gaze of neck pitch/roll/yaw, eyes tilt and one pan joint per eye
// (l_eye_pan = version + vergence/2, r_eye_pan = version − vergence/2), four skin parts
// (l_forearm, l_hand, r_forearm, r_hand). A profile maps these roles onto the URDF's own
// names and frames.
//
// Frames are a link of the URDF plus an optional fixed offset X_LF (xyz in m, rpy in degrees,
// URDF's convention R = Rz(y) Ry(p) Rx(r)); run set-up adds a frame with an offset to the
// model as a link of its own (profile_frames.hpp).
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/config/schema.hpp"
#include "core/control/params.hpp"
#include "core/msg/messages.hpp"

namespace ppsbed::core::robot {

inline constexpr int kArmJoints = 10;  // torso pitch, roll, yaw + 7 arm joints
inline constexpr int kHeadJoints = 6;  // neck pitch, roll, yaw, eyes tilt, l/r eye pan

// Role names of the arm chain (without the arm prefix) and of the gaze joints.
inline constexpr std::array<const char*, kArmJoints> kArmRoles = {
    "torso_pitch",  "torso_roll", "torso_yaw",    "shoulder_pitch", "shoulder_roll",
    "shoulder_yaw", "elbow",      "wrist_prosup", "wrist_pitch",    "wrist_yaw"};
inline constexpr std::array<const char*, kHeadJoints> kHeadRoles = {
    "neck_pitch", "neck_roll", "neck_yaw", "eyes_tilt", "l_eye_pan", "r_eye_pan"};
// The clearance probe's robot parts (sim/clearance), for the optional `parts` map.
inline constexpr std::array<const char*, 8> kPartNames = {
    "l_hand", "l_forearm", "l_upper_arm", "r_hand", "r_forearm", "r_upper_arm", "torso", "head"};

// A URDF link, or `world`, with an optional fixed offset.
struct FrameSpec {
  std::string link;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
  bool has_offset = false;  // xyz or rpy_deg given and not zero
  std::string key;          // the profile key, for messages ("cameras.left")
};

struct ArmProfile {
  std::string base;                            // the chain's base link (fixed to the root frame R)
  FrameSpec end_effector;                      // the controlled hand frame
  std::array<std::string, kArmJoints> joints;  // URDF joint names, chain order
};

// Where a skin part's taxels come from: a CSV file (core/pps/layout.hpp format; its rows of
// this part), or generated on the link's geometry surface at a density.
struct SkinPartProfile {
  FrameSpec frame;     // taxels are expressed in this frame
  std::string taxels;  // file (absolute, resolved); "" = the PPS model folder's taxels.csv
  bool generate = false;
  double density_per_m2 = 0.0;
  std::string geometry = "collision";         // collision | visual: the surface the taxels lie on
  std::optional<Eigen::AlignedBox3d> region;  // generate only inside this box (frame's axes)
  int max_taxels = 0;
};

struct RobotProfile {
  std::string file;  // the profile file, for messages
  std::string dir;   // its folder (relative paths)
  std::string name, description;
  std::string urdf;                       // "" = none (the scenario gives robot.urdf)
  std::vector<std::string> package_path;  // resolved folders, searched before the environment
  std::array<ArmProfile, 2> arms;         // 0 left, 1 right
  std::array<std::string, kHeadJoints> head_joints;  // URDF names, "" = the robot has none
  std::array<FrameSpec, 2> cameras;                  // 0 left, 1 right; link "world" = fixed
  std::optional<CameraIntrinsics> intrinsics;        // both eyes; absent = the scenario's
  std::array<SkinPartProfile, kNumSkinParts> skin;   // core::SkinPart order
  // Controller joint limits by arm role (rad), intersected with the URDF's when
  // control.real_robot_limits; roles not listed keep the URDF's.
  std::vector<std::pair<std::string, std::pair<double, double>>> limits;
  bool shoulder_cables = true;  // the iCub's shoulder cable-length rows apply
  // Clearance parts: links listed here belong to that part; the others by name.
  std::vector<std::pair<std::string, std::vector<std::string>>> parts;
};

config::NodePtr robotProfileSchema();

// The repository's profile folder (models/robots).
std::string defaultProfileDir();
// The profile file a name or path stands for: a path (contains '/' or ends in .yaml,
// relative to base_dir) as it is, else <defaultProfileDir()>/<name>.yaml. An unknown name:
// ConfigError naming `key`, the name and the profiles there (with a suggestion).
std::string profilePath(const std::string& name_or_path, const std::string& base_dir,
                        const std::string& where);

// Reads, checks against the schema and converts a profile file (ConfigError naming the file
// and every bad key).
RobotProfile loadRobotProfile(const std::string& path);

// The default profile (models/robots/icub.yaml).
RobotProfile defaultRobotProfile();

// The role a URDF joint plays in the profile (an arm chain's, with its arm's prefix for the
// arm joints: l_elbow; a gaze role: eyes_tilt), or nullopt when the profile names no such
// joint. A run's model carries the roles' names (profile_apply.hpp).
std::optional<std::string> jointRole(const RobotProfile& profile, const std::string& urdf_joint);
// Every URDF joint name the profile gives (arm chains, then gaze), for suggestions.
std::vector<std::string> profileJointNames(const RobotProfile& profile);

}  // namespace ppsbed::core::robot
