#pragma once
// The truth camera perception is scored against (the perception benchmark, and the
// perception_error_m of runs with a camera): anatomical points of the mannequin's rig
// (sim/human), not where a pose network tends to put its keypoints.
//
//   head       the nose site (the tip of the nose, on the mesh)
//   shoulders  the glenohumeral joint centres (not the `*_keypoint` sites: those sit 2.3 cm
//              above, where BlazePose's annotations put the shoulder, and were calibrated on
//              BlazePose outputs)
//   elbows     the elbow joint centres
//   hands      the hand's centre (perception.pose.hand_point: centre, the default) or the
//              wrist joint centre (wrist: the paper's and BlazePose's "hand" keypoint)
//   hips       the hip joint centres (not the calibrated `*_hip_keypoint` sites)
//   knees, ankles  the joint centres
// The hand's centre is the midpoint of the wrist centre and the middle fingertip (the rig's
// `*_hand_tip` site), its extremity that fingertip. Everything in the world frame W (m).
// The oracle backends' truth is another one: sim/human's keypoints() (the hands at the
// wrists, the shoulders and hips at the annotation sites), which they perceive.
#include <Eigen/Core>
#include <array>

#include "core/msg/body.hpp"
#include "core/msg/messages.hpp"
#include "core/perception/keypoints/landmarks.hpp"
#include "sim/human/skeleton.hpp"

namespace ppsbed::scenarios {

struct AnatomicalTruth {
  std::array<Eigen::Vector3d, core::kNumKeypoints> keypoints_W{};  // hands at the wrists
  std::array<Eigen::Vector3d, 2> hand_centre_W{};                  // [0] left, [1] right
  std::array<Eigen::Vector3d, 2> hand_tip_W{};
  // The 13 points scored: keypoints_W with the hands at their centres for kCentre.
  std::array<Eigen::Vector3d, core::kNumKeypoints> scored(core::keypoints::HandPoint hand) const;
};

// Per keypoint, whether all of it is in the camera's image (X_WC, intrinsics k): a hand's wrist
// centre and fingertip inside the image and its scored point visible in `truth2d`; any other
// keypoint as `truth2d` has it. A hand whose centre is in view but whose fingers are already
// out of the image is not wholly in view.
std::array<bool, core::kNumKeypoints> whollyInView(const AnatomicalTruth& truth,
                                                   const Eigen::Isometry3d& X_WC,
                                                   const core::CameraIntrinsics& k,
                                                   const core::Keypoints2D& truth2d);

// The truth of a posed skeleton (forward kinematics already in `state`).
AnatomicalTruth anatomicalTruth(const sim::human::SkeletonModel& model,
                                const sim::human::SkeletonState& state);

}  // namespace ppsbed::scenarios
