#include "core/robot/profile_frames.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/kinematics/chain.hpp"
#include "core/robot/profile_check.hpp"
#include "tests/core/robot/profile_test_util.hpp"

namespace rob = ppsbed::core::robot;
namespace kin = ppsbed::core::kinematics;
namespace ctl = ppsbed::core::control;
namespace fs = std::filesystem;

namespace {
using ppsbed::core::robot::testing_util::icub;
rob::RobotProfile profileWith(const std::string& find, const std::string& replace) {
  return ppsbed::core::robot::testing_util::icubProfileWith(find, replace, "frames/p.yaml");
}

Eigen::VectorXd someQ(const kin::RobotModel& m, double phase) {
  Eigen::VectorXd q(m.numPositions());
  for (int i = 0; i < q.size(); ++i) q[i] = 0.3 * std::sin(1.7 * i + phase);
  return q;
}
}  // namespace

TEST(ProfileFrames, ProfileOfUrdfLinksLeavesTheModelAlone) {
  kin::RobotModel m = icub();
  const std::size_t links = m.links.size(), joints = m.joints.size();
  const auto f =
      rob::addProfileFrames(m, rob::defaultRobotProfile(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(m.links.size(), links);
  EXPECT_EQ(m.joints.size(), joints);
  EXPECT_EQ(f.end_effector[0], m.linkIndex("l_hand_ee"));
  EXPECT_EQ(f.camera[1], m.linkIndex("r_eye_camera"));
  EXPECT_EQ(f.skin[3], m.linkIndex("r_palm"));
  // And the controller's arm is the hard-coded iCub's.
  for (auto arm : {ctl::Arm::kLeft, ctl::Arm::kRight}) {
    const ctl::ArmSpec s = rob::armSpec(rob::defaultRobotProfile(), arm, m, f);
    const ctl::ArmSpec ref = ctl::ArmSpec::icub(arm);
    EXPECT_EQ(s.tip, ref.tip);
    EXPECT_EQ(s.base, ref.base);
    EXPECT_EQ(s.joints, ref.joints);
    EXPECT_EQ(s.forearm_frame, ref.forearm_frame);
    for (int k = 0; k < rob::kArmJoints; ++k) {
      EXPECT_EQ(s.limits[k].first, ref.limits[k].first) << k;
      EXPECT_EQ(s.limits[k].second, ref.limits[k].second) << k;
    }
    EXPECT_EQ(s.shoulder_cables, ref.shoulder_cables);
  }
}

// A frame with an offset moves with its link: X_RF = X_RL · X_LF at every configuration.
TEST(ProfileFrames, OffsetFramesMoveWithTheirLinks) {
  const auto p = profileWith("left: {link: l_eye_camera}",
                             "left: {link: l_eye, xyz: [0.01, 0.02, -0.03], rpy_deg: [90, 0, 10]}");
  kin::RobotModel m = icub();
  rob::requireProfileFits(p, m);
  const auto f = rob::addProfileFrames(m, p, Eigen::Isometry3d::Identity());
  ASSERT_EQ(m.links[f.camera[0]].name, "ppsbed:cameras.left");
  const int eye = m.linkIndex("l_eye");
  for (double phase : {0.0, 1.0, 2.5}) {
    std::vector<Eigen::Isometry3d> X;
    kin::linkPoses(m, someQ(m, phase), X);
    const Eigen::Isometry3d want = X[eye] * p.cameras[0].X_LF;
    EXPECT_LT((X[f.camera[0]].matrix() - want.matrix()).norm(), 1e-12);
    // A chain to the new frame agrees with the link poses.
    const kin::ChainModel c = kin::makeChain(m, "root_link", "ppsbed:cameras.left");
    kin::ChainState st(c);
    kin::forwardKinematics(c, st, kin::chainPositions(c, someQ(m, phase)));
    EXPECT_LT((st.X_BT.matrix() - want.matrix()).norm(), 1e-12);
  }
}

TEST(ProfileFrames, WorldCamerasStayWhereTheWorldPutsThem) {
  const auto p = profileWith(
      "right: {link: r_eye_camera}",
      "right: {link: world, xyz: [-1.5, 0.2, 1.6], rpy_deg: [0, -90, 0]}");  // z_C = Ry(-90°) z =
                                                                             // -x_W
  kin::RobotModel m = icub();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, 1.25);
  const auto f = rob::addProfileFrames(m, p, X_WR);
  for (double phase : {0.0, 2.0}) {
    std::vector<Eigen::Isometry3d> X;
    kin::linkPoses(m, someQ(m, phase), X);
    const Eigen::Isometry3d X_WC = X_WR * X[f.camera[1]];
    EXPECT_LT((X_WC.translation() - Eigen::Vector3d(-1.5, 0.2, 1.6)).norm(), 1e-12);
    EXPECT_LT((X_WC.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  }
}

TEST(ProfileFrames, AnEndEffectorOffsetBecomesTheControllersTip) {
  // The hand frame given as the hand link plus the URDF's own offset of l_hand_ee.
  const auto p = profileWith("end_effector: {link: l_hand_ee}",
                             "end_effector: {link: l_hand, xyz: [0.0625, 0, -0.02598]}");
  kin::RobotModel m = icub();
  const auto f = rob::addProfileFrames(m, p, Eigen::Isometry3d::Identity());
  const ctl::ArmSpec s = rob::armSpec(p, ctl::Arm::kLeft, m, f);
  EXPECT_EQ(s.tip, "ppsbed:arms.left.end_effector");
  std::vector<Eigen::Isometry3d> X;
  kin::linkPoses(m, someQ(m, 0.4), X);
  EXPECT_LT((X[f.end_effector[0]].matrix() - X[m.linkIndex("l_hand_ee")].matrix()).norm(), 1e-12);
}

TEST(ProfileFrames, RolesMapToTheProfilesJoints) {
  const auto p = profileWith("l_eye_pan: l_eye_pan", "l_eye_pan: \"\"");
  EXPECT_EQ(rob::jointOfRole(p, "l_eye_pan"), "");
  EXPECT_EQ(rob::jointOfRole(p, "neck_yaw"), "neck_yaw");
  EXPECT_EQ(rob::jointOfRole(p, "r_wrist_pitch"), "r_wrist_pitch");
  EXPECT_EQ(rob::jointOfRole(p, "torso_roll"), "torso_roll");
  EXPECT_EQ(rob::jointOfRole(p, "nothing"), "");
}
