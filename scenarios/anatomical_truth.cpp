#include "scenarios/anatomical_truth.hpp"

#include "sim/render/ground_truth.hpp"

namespace ppsbed::scenarios {

namespace hu = sim::human;
using core::Keypoint;

AnatomicalTruth anatomicalTruth(const hu::SkeletonModel& model, const hu::SkeletonState& state) {
  AnatomicalTruth t;
  auto joint = [&](Keypoint k, hu::Joint j) {
    t.keypoints_W[static_cast<int>(k)] = state.p_WJ[hu::idx(j)];
  };
  t.keypoints_W[static_cast<int>(Keypoint::kHead)] =
      hu::sitePosition(model, state, hu::Site::kNose);
  joint(Keypoint::kLeftShoulder, hu::Joint::kLeftShoulder);
  joint(Keypoint::kRightShoulder, hu::Joint::kRightShoulder);
  joint(Keypoint::kLeftElbow, hu::Joint::kLeftElbow);
  joint(Keypoint::kRightElbow, hu::Joint::kRightElbow);
  joint(Keypoint::kLeftHand, hu::Joint::kLeftWrist);
  joint(Keypoint::kRightHand, hu::Joint::kRightWrist);
  joint(Keypoint::kLeftHip, hu::Joint::kLeftHip);
  joint(Keypoint::kRightHip, hu::Joint::kRightHip);
  joint(Keypoint::kLeftKnee, hu::Joint::kLeftKnee);
  joint(Keypoint::kRightKnee, hu::Joint::kRightKnee);
  joint(Keypoint::kLeftAnkle, hu::Joint::kLeftAnkle);
  joint(Keypoint::kRightAnkle, hu::Joint::kRightAnkle);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Eigen::Vector3d wrist = state.p_WJ[hu::idx(hu::limbJoints(left).wrist)];
    t.hand_tip_W[side] =
        hu::sitePosition(model, state, left ? hu::Site::kLeftHandTip : hu::Site::kRightHandTip);
    t.hand_centre_W[side] = 0.5 * (wrist + t.hand_tip_W[side]);
  }
  return t;
}

std::array<Eigen::Vector3d, core::kNumKeypoints> AnatomicalTruth::scored(
    core::keypoints::HandPoint hand) const {
  std::array<Eigen::Vector3d, core::kNumKeypoints> p = keypoints_W;
  if (hand == core::keypoints::HandPoint::kCentre) {
    p[static_cast<int>(Keypoint::kLeftHand)] = hand_centre_W[0];
    p[static_cast<int>(Keypoint::kRightHand)] = hand_centre_W[1];
  }
  return p;
}

std::array<bool, core::kNumKeypoints> whollyInView(const AnatomicalTruth& truth,
                                                   const Eigen::Isometry3d& X_WC,
                                                   const core::CameraIntrinsics& k,
                                                   const core::Keypoints2D& truth2d) {
  std::array<bool, core::kNumKeypoints> in_view{};
  for (int i = 0; i < core::kNumKeypoints; ++i) in_view[i] = truth2d.points[i].valid;
  for (int side = 0; side < 2; ++side) {
    const int hand = static_cast<int>(side == 0 ? Keypoint::kLeftHand : Keypoint::kRightHand);
    const std::array<Eigen::Vector3d, 2> extent = {truth.keypoints_W[hand], truth.hand_tip_W[side]};
    // No depth: the ends are asked only to lie inside the image, not to be unoccluded.
    for (const auto& p : sim::render::projectPoints(extent, X_WC, k, cv::Mat()))
      in_view[hand] = in_view[hand] && p.in_image;
  }
  return in_view;
}

}  // namespace ppsbed::scenarios
