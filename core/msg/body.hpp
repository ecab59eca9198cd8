#pragma once
// Names shared by every stage: the human's 13 keypoints (the paper's), the human's
// body segments (for clearance), and the robot's skin parts (for the PPS).
// Names are the strings used in files, logs and summary.json keys.
#include <array>
#include <optional>
#include <string_view>

namespace ppsbed::core {

// The paper's keypoints: head, shoulders, elbows, hands, hips, knees, ankles.
// Left/right are the person's own.
enum class Keypoint : int {
  kHead = 0,
  kLeftShoulder,
  kRightShoulder,
  kLeftElbow,
  kRightElbow,
  kLeftHand,
  kRightHand,
  kLeftHip,
  kRightHip,
  kLeftKnee,
  kRightKnee,
  kLeftAnkle,
  kRightAnkle,
};
inline constexpr int kNumKeypoints = 13;
inline constexpr std::array<std::string_view, kNumKeypoints> kKeypointNames = {
    "head",  "l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_hand", "r_hand",
    "l_hip", "r_hip",      "l_knee",     "r_knee",  "l_ankle", "r_ankle"};
inline constexpr std::string_view keypointName(Keypoint k) {
  return kKeypointNames[static_cast<int>(k)];
}
std::optional<Keypoint> keypointFromName(std::string_view name);

// Human body segments with true geometry (capsules) for clearance.
enum class HumanPart : int {
  kHead = 0,
  kNeck,
  kTorso,
  kLeftUpperArm,
  kRightUpperArm,
  kLeftForearm,
  kRightForearm,
  kLeftHand,
  kRightHand,
  kLeftThigh,
  kRightThigh,
  kLeftShank,
  kRightShank,
};
inline constexpr int kNumHumanParts = 13;
inline constexpr std::array<std::string_view, kNumHumanParts> kHumanPartNames = {
    "head",   "neck",   "torso",   "l_upper_arm", "r_upper_arm", "l_forearm", "r_forearm",
    "l_hand", "r_hand", "l_thigh", "r_thigh",     "l_shank",     "r_shank"};
inline constexpr std::string_view humanPartName(HumanPart p) {
  return kHumanPartNames[static_cast<int>(p)];
}
std::optional<HumanPart> humanPartFromName(std::string_view name);

// Robot skin parts that carry PPS receptive fields.
enum class SkinPart : int { kLeftForearm = 0, kLeftHand, kRightForearm, kRightHand };
inline constexpr int kNumSkinParts = 4;
inline constexpr std::array<std::string_view, kNumSkinParts> kSkinPartNames = {
    "l_forearm", "l_hand", "r_forearm", "r_hand"};
// The URDF frame in which each skin part's taxels are expressed.
inline constexpr std::array<std::string_view, kNumSkinParts> kSkinPartFrames = {
    "l_forearm_skin", "l_palm", "r_forearm_skin", "r_palm"};
inline constexpr std::string_view skinPartName(SkinPart p) {
  return kSkinPartNames[static_cast<int>(p)];
}
std::optional<SkinPart> skinPartFromName(std::string_view name);

}  // namespace ppsbed::core
