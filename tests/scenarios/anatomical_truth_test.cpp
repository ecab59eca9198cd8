// The anatomical truth of camera perception against the rig's own definitions: joint
// centres, the nose site, the hand's centre half-way to the fingertip; and how far it lies
// from the oracle's keypoints (the annotation sites of sim/human's placeKeypointSites).
#include "scenarios/anatomical_truth.hpp"

#include <gtest/gtest.h>

#include "sim/human/dofs.hpp"
#include "sim/human/mannequin.hpp"

namespace ppsbed::scenarios {
namespace {

namespace hu = sim::human;
using core::Keypoint;
constexpr int I(Keypoint k) { return static_cast<int>(k); }

hu::Mannequin posed() {
  hu::Mannequin m = hu::Mannequin::load({});
  hu::HumanPose pose;
  std::vector<double> a(hu::dofTable().size(), 0.0);
  a[hu::dofIndex("l_shoulder_flexion")] = 0.9;
  a[hu::dofIndex("l_elbow_flexion")] = 0.7;
  a[hu::dofIndex("r_wrist_flexion")] = 0.5;
  hu::dofsToRotations(a, pose.q);
  pose.X_WH =
      Eigen::Translation3d(-0.7, 0.1, 0.0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  m.setPose(pose);
  return m;
}

TEST(AnatomicalTruth, JointCentresNoseAndHandCentres) {
  const hu::Mannequin m = posed();
  const hu::SkeletonState& st = m.state();
  const AnatomicalTruth t = anatomicalTruth(m.skeleton(), st);
  const auto joint = [&](hu::Joint j) { return st.p_WJ[hu::idx(j)]; };
  EXPECT_EQ(t.keypoints_W[I(Keypoint::kLeftShoulder)], joint(hu::Joint::kLeftShoulder));
  EXPECT_EQ(t.keypoints_W[I(Keypoint::kRightHip)], joint(hu::Joint::kRightHip));
  EXPECT_EQ(t.keypoints_W[I(Keypoint::kLeftHand)], joint(hu::Joint::kLeftWrist));
  EXPECT_EQ(t.keypoints_W[I(Keypoint::kRightAnkle)], joint(hu::Joint::kRightAnkle));
  EXPECT_EQ(t.keypoints_W[I(Keypoint::kHead)], m.keypoints_W()[I(Keypoint::kHead)]);  // the nose
  // The hand's centre: half-way from the wrist centre to the fingertip, whatever the pose.
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d wrist = joint(side == 0 ? hu::Joint::kLeftWrist : hu::Joint::kRightWrist);
    EXPECT_NEAR((t.hand_centre_W[side] - wrist).norm(),
                (t.hand_tip_W[side] - t.hand_centre_W[side]).norm(), 1e-12);
    EXPECT_NEAR((t.hand_tip_W[side] - wrist).norm(), 0.108 * m.skeleton().height,
                0.02);  // Winter: hand 0.108 H
  }
  const auto wrist = t.scored(core::keypoints::HandPoint::kWrist);
  const auto centre = t.scored(core::keypoints::HandPoint::kCentre);
  EXPECT_EQ(wrist[I(Keypoint::kLeftHand)], t.keypoints_W[I(Keypoint::kLeftHand)]);
  EXPECT_EQ(centre[I(Keypoint::kRightHand)], t.hand_centre_W[1]);
  EXPECT_EQ(centre[I(Keypoint::kHead)], wrist[I(Keypoint::kHead)]);
}

// The oracle's shoulders and hips are the annotation sites: 0.0134 H above the joints and
// 0.0050 H medial (shoulders), 0.0099 H above and 0.0019 H lateral (hips), in the chest's
// and pelvis's frames (sim/human placeKeypointSites) — neutral trunk here, so in H; the rig
// file keeps 0.1 mm.
TEST(AnatomicalTruth, DiffersFromTheOraclesSitesByTheAnnotationOffsets) {
  hu::Mannequin m = hu::Mannequin::load({});
  m.setPose(hu::HumanPose{});
  const AnatomicalTruth t = anatomicalTruth(m.skeleton(), m.state());
  const double H = m.skeleton().height;
  const Eigen::Vector3d ls =
      m.keypoints_W()[I(Keypoint::kLeftShoulder)] - t.keypoints_W[I(Keypoint::kLeftShoulder)];
  EXPECT_NEAR(ls.z(), 0.0134 * H, 1e-4);
  EXPECT_NEAR(ls.y(), -0.0050 * H, 1e-4);
  const Eigen::Vector3d rh =
      m.keypoints_W()[I(Keypoint::kRightHip)] - t.keypoints_W[I(Keypoint::kRightHip)];
  EXPECT_NEAR(rh.z(), 0.0099 * H, 1e-4);
  EXPECT_NEAR(rh.y(), -0.0019 * H, 1e-4);
}

// A hand is wholly in view when its wrist and fingertip project inside the image (camera at
// the origin looking along +z, 320 x 240, f = 257.34 px: 1 m below the axis at 1 m is v =
// 120 + 257 = 377 px, out of the image; 0.1 m is v = 146 px) and its scored point is visible.
TEST(AnatomicalTruth, WhollyInViewAsksForTheHandsExtent) {
  AnatomicalTruth t;
  for (auto& p : t.keypoints_W) p = Eigen::Vector3d(0, 0, 1);
  t.hand_tip_W[0] = Eigen::Vector3d(0, 0.1, 1);  // left hand: inside the image
  t.hand_tip_W[1] = Eigen::Vector3d(0, 1.0, 1);  // right hand: fingers below the image
  core::Keypoints2D truth2d;
  for (auto& p : truth2d.points) p.valid = true;
  truth2d.points[I(Keypoint::kRightElbow)].valid = false;  // others follow truth2d
  const core::CameraIntrinsics k;
  auto in_view = whollyInView(t, Eigen::Isometry3d::Identity(), k, truth2d);
  EXPECT_TRUE(in_view[I(Keypoint::kLeftHand)]);
  EXPECT_FALSE(in_view[I(Keypoint::kRightHand)]);
  EXPECT_TRUE(in_view[I(Keypoint::kHead)]);
  EXPECT_FALSE(in_view[I(Keypoint::kRightElbow)]);
  // The scored point hidden (truth2d invalid): not in view, whatever its extent.
  truth2d.points[I(Keypoint::kLeftHand)].valid = false;
  EXPECT_FALSE(whollyInView(t, Eigen::Isometry3d::Identity(), k, truth2d)[I(Keypoint::kLeftHand)]);
  // A wrist behind the camera is not in the image.
  truth2d.points[I(Keypoint::kLeftHand)].valid = true;
  t.keypoints_W[I(Keypoint::kLeftHand)] = Eigen::Vector3d(0, 0, -0.2);
  EXPECT_FALSE(whollyInView(t, Eigen::Isometry3d::Identity(), k, truth2d)[I(Keypoint::kLeftHand)]);
}

}  // namespace
}  // namespace ppsbed::scenarios
