#include "sim/world/robot_world.hpp"

#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <cstring>
#include <random>

namespace kin = ppsbed::core::kinematics;
using ppsbed::sim::world::RobotWorld;
using ppsbed::sim::world::WorldParams;

namespace {
const kin::RobotModel& icub() {
  static const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  return m;
}
Eigen::VectorXd randomConfiguration(const kin::RobotModel& m, std::mt19937_64& rng) {
  Eigen::VectorXd q(m.numPositions());
  for (int k = 0; k < q.size(); ++k) {
    const auto& j = m.joints[m.movable[k]];
    q[k] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
  }
  return q;
}
int index(const kin::RobotModel& m, const std::string& joint) {
  return m.joints[m.jointIndex(joint)].movable_index;
}
}  // namespace

TEST(RobotWorld, BulletLinkPosesEqualCoreFkAt1000Configurations) {
  RobotWorld world(icub());
  const Eigen::Isometry3d X_WR = world.params().X_WR;
  std::mt19937_64 rng(11);
  std::vector<Eigen::Isometry3d> X_WL, X_RL;
  double worst_p = 0, worst_r = 0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::VectorXd q = randomConfiguration(icub(), rng);
    world.resetJointPositions(q);
    world.linkPoses(X_WL);
    kin::linkPoses(icub(), q, X_RL);
    for (std::size_t l = 0; l < X_RL.size(); ++l) {
      const Eigen::Isometry3d X = X_WR * X_RL[l];
      worst_p = std::max(worst_p, (X.translation() - X_WL[l].translation()).norm());
      worst_r =
          std::max(worst_r, Eigen::AngleAxisd(X.linear().transpose() * X_WL[l].linear()).angle());
    }
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

TEST(RobotWorld, PositionDirectServoReachesTargetUnderGravityWithVelocityCap) {
  WorldParams p;
  p.velocity_cap = 30.0 * M_PI / 180;
  RobotWorld world(icub(), p);
  Eigen::VectorXd q0 = world.jointPositions();
  Eigen::VectorXd target = q0;
  const int elbow = index(icub(), "l_elbow"), sp = index(icub(), "l_shoulder_pitch");
  target[elbow] = 60.0 * M_PI / 180;
  target[sp] = -40.0 * M_PI / 180;
  world.setPositionTargets(target);
  double max_speed = 0;
  for (int i = 0; i < 3000; ++i) {
    world.step();
    // A step command jolts the distal joints in the very first millisecond (a real
    // position-direct command arrives smoothed by the minimum-jerk filter); from then on
    // no joint may exceed the cap.
    if (i >= 5) max_speed = std::max(max_speed, world.jointVelocities().cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(world.time(), 3.0, 1e-9);
  EXPECT_NEAR(world.jointPositions()[elbow], target[elbow], 2e-3);
  EXPECT_NEAR(world.jointPositions()[sp], target[sp], 2e-3);
  EXPECT_LT(max_speed, p.velocity_cap * 1.05);
  // 40° at 30°/s takes 1.33 s: after 0.5 s the shoulder is still on its way.
  RobotWorld w2(icub(), p);
  w2.setPositionTargets(target);
  for (int i = 0; i < 500; ++i) w2.step();
  EXPECT_GT(w2.jointPositions()[sp], target[sp] + 0.1);
}

TEST(RobotWorld, HoldsItsPoseAgainstGravity) {
  RobotWorld world(icub());
  Eigen::VectorXd q = world.jointPositions();
  q[index(icub(), "l_shoulder_pitch")] = -0.8;
  q[index(icub(), "l_elbow")] = 1.2;
  world.resetJointPositions(q);
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_LT((world.jointPositions() - q).cwiseAbs().maxCoeff(), 2e-3);
}

TEST(RobotWorld, DeterministicStepping) {
  auto run = [] {
    RobotWorld world(icub());
    Eigen::VectorXd t = world.jointPositions();
    t[index(icub(), "l_elbow")] = 1.0;
    world.setPositionTargets(t);
    for (int i = 0; i < 500; ++i) world.step();
    return world.jointPositions();
  };
  const Eigen::VectorXd a = run(), b = run();
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
}

TEST(RobotWorld, RejectsNonFiniteTargets) {
  RobotWorld world(icub());
  Eigen::VectorXd t = world.jointPositions();
  t[0] = std::nan("");
  EXPECT_THROW(world.setPositionTargets(t), std::invalid_argument);
}

TEST(RobotWorld, LockedJointsStayAndTheRestMatchesFk) {
  WorldParams p;
  const auto& m = icub();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.numPositions());
  q[index(m, "r_elbow")] = 0.7;
  q[index(m, "neck_pitch")] = -0.3;
  q[index(m, "l_elbow")] = 0.5;
  for (const char* j : {"r_elbow", "neck_pitch", "torso_pitch", "torso_roll", "torso_yaw"})
    p.locked_joints[j] = q[index(m, j)];
  RobotWorld world(m, p);
  world.resetJointPositions(q);
  for (int i = 0; i < 200; ++i) world.step();
  EXPECT_DOUBLE_EQ(world.jointPositions()[index(m, "r_elbow")], 0.7);
  EXPECT_DOUBLE_EQ(world.jointPositions()[index(m, "neck_pitch")], -0.3);
  EXPECT_NEAR(world.jointPositions()[index(m, "l_elbow")], 0.5, 2e-3);
  std::vector<Eigen::Isometry3d> X_WL, X_RL;
  world.linkPoses(X_WL);
  kin::linkPoses(m, world.jointPositions(), X_RL);
  for (std::size_t l = 0; l < X_RL.size(); ++l)
    EXPECT_LT(((p.X_WR * X_RL[l]).translation() - X_WL[l].translation()).norm(), 1e-9)
        << m.links[l].name;
}

namespace {
// The circle scenario's world: the torso and the left arm move (10 joints), the rest is
// locked; the targets move like a 50 Hz position-direct stream.
struct TrackingRun {
  explicit TrackingRun(bool shortcut) : world(icub(), params(shortcut)) {
    world.resetJointPositions(start());
  }
  static WorldParams params(bool shortcut) {
    WorldParams p;
    p.servo_shortcut = shortcut;
    for (const auto& name : icub().positionNames())
      if (!moving(name)) p.locked_joints[name] = 0.0;
    return p;
  }
  static bool moving(const std::string& name) {
    return name.rfind("torso_", 0) == 0 ||
           (name.rfind("l_", 0) == 0 && name != "l_eye_pan" && name.find("hand") == name.npos);
  }
  static Eigen::VectorXd start() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(icub().numPositions());
    q[index(icub(), "l_shoulder_pitch")] = -0.5;
    q[index(icub(), "l_shoulder_roll")] = 0.45;
    q[index(icub(), "l_elbow")] = 1.35;
    return q;
  }
  // Targets along slow sines of a few degrees, a new one every 20 steps.
  Eigen::VectorXd target(int step) const {
    const double t = 0.02 * (step / 20);
    Eigen::VectorXd q = start();
    for (int k = 0; k < q.size(); ++k)
      if (moving(icub().joints[icub().movable[k]].name))
        q[k] += 0.15 * std::sin(2 * M_PI * 0.3 * t + k);
    return q;
  }
  RobotWorld world;
};
}  // namespace

// The shortcut sets the velocities that Bullet's exact solve would give when no servo
// saturates: stepped side by side with the same targets, the two worlds agree at every
// step, and both kinds of step occur (the torso saturates after each new target).
TEST(RobotWorld, ServoShortcutMatchesBulletsConstraintSolve) {
  TrackingRun fast(true), solved(false);
  double worst_q = 0, worst_v = 0;
  for (int i = 0; i < 3000; ++i) {
    if (i % 20 == 0) {
      fast.world.setPositionTargets(fast.target(i));
      solved.world.setPositionTargets(solved.target(i));
    }
    fast.world.step();
    solved.world.step();
    worst_q = std::max(
        worst_q,
        (fast.world.jointPositions() - solved.world.jointPositions()).cwiseAbs().maxCoeff());
    worst_v = std::max(
        worst_v,
        (fast.world.jointVelocities() - solved.world.jointVelocities()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_v, 1e-10);
  EXPECT_EQ(solved.world.stepCounts().shortcut, 0);
  EXPECT_GT(fast.world.stepCounts().shortcut, 1000);
  EXPECT_GT(fast.world.stepCounts().solved, 100);
  // and the motion is real: the joints travelled
  EXPECT_GT((fast.world.jointPositions() - TrackingRun::start()).cwiseAbs().maxCoeff(), 0.05);
}

// A joint outside its limits (a reset may put it there) is left to Bullet's limit rows.
TEST(RobotWorld, ServoShortcutLeavesAJointPastItsLimitToBullet) {
  TrackingRun run(true);
  Eigen::VectorXd q = TrackingRun::start();
  const kin::Joint& elbow = icub().joints[icub().jointIndex("l_elbow")];
  q[elbow.movable_index] = elbow.upper + 0.05;
  run.world.resetJointPositions(q);
  run.world.setPositionTargets(q);
  for (int i = 0; i < 5; ++i) run.world.step();
  EXPECT_EQ(run.world.stepCounts().shortcut, 0);
  EXPECT_EQ(run.world.stepCounts().solved, 5);
  EXPECT_LT(run.world.jointPositions()[elbow.movable_index], elbow.upper + 0.05);
}

// A body with contact response touching the robot adds contact rows to Bullet's solve: the
// shortcut must leave those steps to Bullet (the human's capsules, without response, don't).
TEST(RobotWorld, ServoShortcutLeavesContactsWithResponseToBullet) {
  TrackingRun run(true);
  std::vector<Eigen::Isometry3d> X_WL;
  run.world.linkPoses(X_WL);
  const Eigen::Vector3d p_WH = X_WL[icub().linkIndex("l_forearm")].translation();
  btBoxShape box(btVector3(0.05, 0.05, 0.05));
  btCollisionObject obstacle;
  obstacle.setCollisionShape(&box);
  obstacle.getWorldTransform().setOrigin(btVector3(p_WH.x(), p_WH.y(), p_WH.z()));
  // without response, the box is only sensed
  obstacle.setCollisionFlags(obstacle.getCollisionFlags() |
                             btCollisionObject::CF_NO_CONTACT_RESPONSE);
  run.world.collisionWorld().addCollisionObject(&obstacle);
  for (int i = 0; i < 10; ++i) run.world.step();
  EXPECT_EQ(run.world.stepCounts().shortcut, 10);
  EXPECT_GT(run.world.collisionWorld().getDispatcher()->getNumManifolds(), 0);
  // with response, it pushes the forearm
  obstacle.setCollisionFlags(obstacle.getCollisionFlags() &
                             ~btCollisionObject::CF_NO_CONTACT_RESPONSE);
  for (int i = 0; i < 10; ++i) run.world.step();
  EXPECT_EQ(run.world.stepCounts().shortcut, 10);
  EXPECT_EQ(run.world.stepCounts().solved, 10);
  run.world.collisionWorld().removeCollisionObject(&obstacle);
}
