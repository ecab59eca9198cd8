#include "core/kinematics/chain.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/core/kinematics/dh_reference.hpp"

namespace kin = ppsbed::core::kinematics;
using ppsbed::test::dhFrame;

namespace {
const kin::RobotModel& icub() {
  static const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  return m;
}

Eigen::VectorXd randomWithin(const kin::ChainModel& c, std::mt19937_64& rng) {
  Eigen::VectorXd q(c.size());
  for (int j = 0; j < c.size(); ++j) {
    std::uniform_real_distribution<double> u(c.lower[j], c.upper[j]);
    q[j] = u(rng);
  }
  return q;
}

void expectPoseNear(const Eigen::Isometry3d& X, const Eigen::Matrix4d& T, double tol) {
  EXPECT_LT((X.translation() - T.block<3, 1>(0, 3)).norm(), tol);
  EXPECT_LT((X.linear() - T.block<3, 3>(0, 0)).norm(), tol);
}
}  // namespace

TEST(Chain, ArmMatchesIndependentDhAt1000Configurations) {
  for (bool left : {true, false}) {
    const std::string s = left ? "l_" : "r_";
    const auto rows = left ? ppsbed::test::leftArmRows() : ppsbed::test::rightArmRows();
    const kin::ChainModel ee = kin::makeChain(icub(), "root_link", s + "hand_ee");
    const kin::ChainModel skin = kin::makeChain(icub(), "root_link", s + "forearm_skin");
    ASSERT_EQ(ee.size(), 10);
    ASSERT_EQ(skin.size(), 8);  // up to and including the wrist prosup joint
    kin::ChainState st(ee), st_skin(skin);
    std::mt19937_64 rng(42);
    for (int i = 0; i < 1000; ++i) {
      const Eigen::VectorXd q = randomWithin(ee, rng);
      kin::forwardKinematics(ee, st, q);
      expectPoseNear(st.X_BT, dhFrame(rows, q, 9), 1e-9);
      kin::forwardKinematics(skin, st_skin, q.head(8));
      expectPoseNear(st_skin.X_BT, dhFrame(rows, q, 7), 1e-9);
    }
  }
}

TEST(Chain, EyeCameraMatchesDhEyeFrame) {
  for (bool left : {true, false}) {
    const kin::ChainModel cam =
        kin::makeChain(icub(), "root_link", left ? "l_eye_camera" : "r_eye_camera");
    ASSERT_EQ(cam.size(), 8);
    kin::ChainState st(cam);
    std::mt19937_64 rng(7);
    for (int i = 0; i < 1000; ++i) {
      const Eigen::VectorXd q = randomWithin(cam, rng);
      kin::forwardKinematics(cam, st, q);
      const Eigen::Matrix4d T = dhFrame(ppsbed::test::eyeRows(left), q, 7);
      EXPECT_LT((st.X_BT.translation() - T.block<3, 1>(0, 3)).norm(), 1e-9);
      // The DH eye frame's z is the optical axis; the camera frame keeps it as its +z.
      EXPECT_LT((st.X_BT.linear().col(2) - T.block<3, 1>(0, 2)).norm(), 1e-9);
    }
  }
}

TEST(Chain, SpecCheckValuesAtZero) {
  const auto& m = icub();
  std::vector<Eigen::Isometry3d> X;
  kin::linkPoses(m, Eigen::VectorXd::Zero(m.numPositions()), X);
  auto p = [&](const char* n) { return X[m.linkIndex(n)].translation(); };
  EXPECT_LT((p("l_palm") - Eigen::Vector3d(-0.0108, -0.0841, -0.1808)).norm(), 1e-4);
  EXPECT_LT((p("r_palm") - Eigen::Vector3d(-0.0108, 0.0841, -0.1808)).norm(), 1e-4);
  EXPECT_LT((p("l_eye_camera") - Eigen::Vector3d(-0.0564, -0.034, 0.3468)).norm(), 1e-4);
  EXPECT_NEAR(p("l_elbow_1").z(), 0.023, 1e-3);
  EXPECT_NEAR(p("l_forearm_skin").z(), -0.118, 1e-3);
  // The camera looks forward (−x of R) with image right = +y and image down = −z.
  const Eigen::Matrix3d R = X[m.linkIndex("l_eye_camera")].linear();
  EXPECT_LT((R.col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((R.col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
}

TEST(Chain, JacobianMatchesCentralDifferences) {
  const kin::ChainModel c = kin::makeChain(icub(), "root_link", "l_hand_ee");
  kin::ChainState st(c), plus(c), minus(c);
  kin::Matrix6Xd J;
  std::mt19937_64 rng(3);
  const double h = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const Eigen::VectorXd q = randomWithin(c, rng);
    kin::forwardKinematics(c, st, q);
    // A point on the forearm link (joint 7 = wrist prosup), away from its origin.
    const Eigen::Vector3d p_L(0.01, -0.05, 0.03);
    for (int last : {9, 7, 5}) {
      const Eigen::Vector3d p_B = st.X_BJ[last] * p_L;
      kin::pointJacobian(c, st, p_B, last, J);
      for (int j = 0; j < c.size(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        kin::forwardKinematics(c, plus, qp);
        kin::forwardKinematics(c, minus, qm);
        const Eigen::Vector3d v = (plus.X_BJ[last] * p_L - minus.X_BJ[last] * p_L) / (2 * h);
        const Eigen::AngleAxisd w(plus.X_BJ[last].linear() * minus.X_BJ[last].linear().transpose());
        const Eigen::Vector3d omega = w.axis() * w.angle() / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, j) - v).norm(), 1e-6) << "joint " << j << " last " << last;
        EXPECT_LT((J.block<3, 1>(3, j) - omega).norm(), 1e-6) << "joint " << j << " last " << last;
      }
    }
  }
}

TEST(Chain, JointsDistalToThePointHaveZeroColumns) {
  const kin::ChainModel c = kin::makeChain(icub(), "root_link", "l_hand_ee");
  kin::ChainState st(c);
  kin::forwardKinematics(c, st,
                         Eigen::VectorXd::Constant(10, 0.2).cwiseMax(c.lower).cwiseMin(c.upper));
  kin::Matrix6Xd J;
  kin::pointJacobian(c, st, st.X_BJ[6].translation() + Eigen::Vector3d(0, 0, 0.05), 6, J);
  EXPECT_EQ(J.rightCols(3).norm(), 0.0);
  EXPECT_GT(J.leftCols(7).norm(), 0.0);
}

TEST(Chain, LimitsComeFromTheTable) {
  const kin::ChainModel c = kin::makeChain(icub(), "root_link", "l_hand_ee");
  EXPECT_EQ(c.joint_names[3], "l_shoulder_pitch");
  EXPECT_NEAR(c.lower[3], -95.5 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.upper[4], 160.8 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.lower[6], 5.5 * M_PI / 180, 1e-12);
}
