#include "core/kinematics/robot_model.hpp"

#include <gtest/gtest.h>

#include "core/kinematics/chain.hpp"

namespace kin = ppsbed::core::kinematics;

namespace {
const std::string kUrdf = std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf";
}

TEST(RobotModel, LoadsTheIcubUpperBody) {
  const kin::RobotModel m = kin::loadUrdfFile(kUrdf);
  EXPECT_EQ(m.links[0].name, "root_link");
  EXPECT_EQ(m.numPositions(), 23);  // torso 3, arms 2 x 7, neck 3, eyes tilt, 2 eye pans
  for (const char* f : {"l_eye_camera", "r_eye_camera", "l_forearm_skin", "r_forearm_skin",
                        "l_palm", "r_palm", "l_hand_ee", "r_hand_ee"})
    EXPECT_TRUE(m.hasLink(f)) << f;
  const auto names = m.positionNames();
  EXPECT_EQ(names[0], "torso_pitch");
  EXPECT_EQ(names[1], "torso_roll");
  EXPECT_EQ(names[2], "torso_yaw");
  EXPECT_NEAR(m.links[m.linkIndex("chest")].inertial.mass, 7.638, 1e-12);
  EXPECT_FALSE(m.links[m.linkIndex("l_forearm")].visuals.empty());
  EXPECT_FALSE(m.links[m.linkIndex("l_forearm")].collisions.empty());
}

TEST(RobotModel, LinkPosesAgreeWithChains) {
  const kin::RobotModel m = kin::loadUrdfFile(kUrdf);
  Eigen::VectorXd q(m.numPositions());
  for (int i = 0; i < q.size(); ++i) q[i] = 0.1 * std::sin(1.3 * i + 0.2);
  std::vector<Eigen::Isometry3d> X;
  kin::linkPoses(m, q, X);
  for (const char* f : {"l_hand_ee", "r_forearm_skin", "l_eye_camera", "r_eye_camera"}) {
    const kin::ChainModel c = kin::makeChain(m, "root_link", f);
    kin::ChainState st(c);
    kin::forwardKinematics(c, st, kin::chainPositions(c, q));
    EXPECT_LT((st.X_BT.matrix() - X[m.linkIndex(f)].matrix()).norm(), 1e-12) << f;
  }
}
