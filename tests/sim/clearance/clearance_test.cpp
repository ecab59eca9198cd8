// Clearance against analytic distances: capsule–capsule, capsule–box, capsule–cylinder,
// capsule–sphere, penetration, and the grouping of shapes into robot parts.
#include "sim/clearance/clearance.hpp"

#include "core/input/input_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace ppsbed::sim::clearance {
namespace {

using core::HumanPart;
using core::kinematics::GeometryType;
using human::Capsule;

constexpr double kTol = 1e-6;

Capsule cap(Eigen::Vector3d a, Eigen::Vector3d b, double r) { return {a, b, r}; }

// Reference: closest distance between segments [p1,q1] and [p2,q2] (Ericson, "Real-Time
// Collision Detection", 5.1.9), written here independently of Bullet.
double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                       const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-15 && e <= 1e-15) return r.norm();
  if (a <= 1e-15) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-15) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-15 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// Reference: distance from a point to an axis-aligned box centred at 0 with half extents h.
double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Reference: segment–box distance by golden-section search (the function is convex along
// the segment while it is outside the box).
double segmentBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& h) {
  auto f = [&](double s) { return pointBoxDistance(a + s * (b - a), h); };
  double lo = 0, hi = 1;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({f(0.5 * (lo + hi)), f(0.0), f(1.0)});
}

TEST(CapsuleCapsule, ParallelCapsules) {
  const auto d = capsuleCapsuleDistance(cap({0, 0, 0}, {0, 0, 1}, 0.1),
                                        cap({0.5, 0, 0.2}, {0.5, 0, 0.8}, 0.05));
  EXPECT_NEAR(d.distance, 0.35, kTol);
  EXPECT_NEAR(d.p_Wa.x(), 0.1, kTol);
  EXPECT_NEAR(d.p_Wb.x(), 0.45, kTol);
}

TEST(CapsuleCapsule, CrossedCapsulesWitnessPoints) {
  const auto d = capsuleCapsuleDistance(cap({-1, 0, 0}, {1, 0, 0}, 0.07),
                                        cap({0, -1, 0.4}, {0, 1, 0.4}, 0.03));
  EXPECT_NEAR(d.distance, 0.3, kTol);
  EXPECT_NEAR((d.p_Wa - Eigen::Vector3d(0, 0, 0.07)).norm(), 0.0, kTol);
  EXPECT_NEAR((d.p_Wb - Eigen::Vector3d(0, 0, 0.37)).norm(), 0.0, kTol);
}

TEST(CapsuleCapsule, EndToEnd) {
  const auto d = capsuleCapsuleDistance(cap({0, 0, 0}, {0, 0, 0.3}, 0.05),
                                        cap({0.3, 0.4, 0.3}, {1, 1, 1}, 0.02));
  EXPECT_NEAR(d.distance, 0.5 - 0.07, kTol);
}

TEST(CapsuleCapsule, PenetrationIsNegative) {
  const auto d =
      capsuleCapsuleDistance(cap({0, 0, 0}, {0, 0, 1}, 0.1), cap({0.12, 0, 0}, {0.12, 0, 1}, 0.1));
  EXPECT_NEAR(d.distance, 0.12 - 0.2, 1e-6);
}

TEST(CapsuleCapsule, RandomPairsMatchSegmentDistance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5), ur(0.01, 0.08);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d a0(u(rng), u(rng), u(rng)), a1(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b0(u(rng), u(rng), u(rng)), b1(u(rng), u(rng), u(rng));
    const double ra = ur(rng), rb = ur(rng);
    const double ref = segmentDistance(a0, a1, b0, b1) - ra - rb;
    if (ref < 0.0) continue;  // separated pairs only: the reference is exact there
    const auto d = capsuleCapsuleDistance(cap(a0, a1, ra), cap(b0, b1, rb));
    ASSERT_NEAR(d.distance, ref, kTol) << "pair " << i;
    // Witness points lie on the surfaces and are `distance` apart.
    EXPECT_NEAR((d.p_Wa - d.p_Wb).norm(), ref, 1e-5);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

RobotShape box(Eigen::Vector3d size, Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity()) {
  RobotShape s;
  s.type = GeometryType::kBox;
  s.size = size;
  s.X_LG = X_LG;
  return s;
}

TEST(CapsuleBox, AboveAFace) {
  const auto d = shapeCapsuleDistance(box({0.2, 0.4, 0.6}), Eigen::Isometry3d::Identity(),
                                      cap({0, 0, 0.5}, {0, 0, 0.9}, 0.05));
  EXPECT_NEAR(d.distance, 0.5 - 0.3 - 0.05, kTol);
  EXPECT_NEAR(d.p_Wa.z(), 0.3, kTol);
  EXPECT_NEAR(d.p_Wb.z(), 0.45, kTol);
}

TEST(CapsuleBox, BesideAnEdgeAndACorner) {
  // Segment parallel to x, off the edge (y = 0.2, z = 0.3) by (0.03, 0.04): 0.05 from it.
  const auto e = shapeCapsuleDistance(box({0.2, 0.4, 0.6}), Eigen::Isometry3d::Identity(),
                                      cap({-0.05, 0.23, 0.34}, {0.05, 0.23, 0.34}, 0.01));
  EXPECT_NEAR(e.distance, 0.05 - 0.01, kTol);
  // Sphere-like capsule off the corner (0.1, 0.2, 0.3) along (1, 2, 2)/3 by 0.09.
  const Eigen::Vector3d p = Eigen::Vector3d(0.1, 0.2, 0.3) + 0.09 * Eigen::Vector3d(1, 2, 2) / 3;
  const auto c = shapeCapsuleDistance(box({0.2, 0.4, 0.6}), Eigen::Isometry3d::Identity(),
                                      cap(p, p + 0.2 * Eigen::Vector3d(1, 2, 2) / 3, 0.02));
  EXPECT_NEAR(c.distance, 0.07, kTol);
}

TEST(CapsuleBox, RandomPosesMatchReference) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.6, 0.6), ang(-3.14, 3.14);
  const Eigen::Vector3d half(0.05, 0.1, 0.15);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
    X_WL.linear() =
        (Eigen::AngleAxisd(ang(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()))
            .toRotationMatrix();
    X_WL.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.2;
    Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
    X_LG.linear() = Eigen::AngleAxisd(ang(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_LG.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const double r = 0.03;
    const Eigen::Isometry3d X_GW = (X_WL * X_LG).inverse();
    const double ref = segmentBoxDistance(X_GW * a, X_GW * b, half) - r;
    if (ref < 1e-4) continue;
    const auto d = shapeCapsuleDistance(box(2 * half, X_LG), X_WL, cap(a, b, r));
    ASSERT_NEAR(d.distance, ref, kTol) << "pose " << i;
    EXPECT_NEAR(pointBoxDistance(X_GW * d.p_Wa, half), 0.0, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(CapsuleBox, CapsuleInsideTheBoxPenetrates) {
  // Core segment 0.02 inside the top face: penetration 0.02 + radius.
  const auto d = shapeCapsuleDistance(box({0.4, 0.4, 0.4}), Eigen::Isometry3d::Identity(),
                                      cap({-0.1, 0, 0.18}, {0.1, 0, 0.18}, 0.03));
  EXPECT_NEAR(d.distance, -(0.02 + 0.03), 1e-4);
}

TEST(CapsuleCylinder, BesideTheSide) {
  RobotShape s;
  s.type = GeometryType::kCylinder;
  s.size = {0.04, 0.04, 0.3};
  const auto d = shapeCapsuleDistance(s, Eigen::Isometry3d::Identity(),
                                      cap({0.2, 0, -0.1}, {0.2, 0, 0.1}, 0.05));
  EXPECT_NEAR(d.distance, 0.2 - 0.04 - 0.05, kTol);
}

TEST(CapsuleSphere, CentreToSegment) {
  RobotShape s;
  s.type = GeometryType::kSphere;
  s.size = {0.05, 0.05, 0.05};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.3, 0.4, 0);
  const auto d = shapeCapsuleDistance(s, X, cap({0, 0, -1}, {0, 0, 1}, 0.1));
  EXPECT_NEAR(d.distance, 0.5 - 0.15, kTol);
}

TEST(LinkNames, GroupIntoParts) {
  EXPECT_EQ(robotPartOfLink("l_hand"), RobotPart::kLeftHand);
  EXPECT_EQ(robotPartOfLink("l_wrist_1"), RobotPart::kLeftHand);
  EXPECT_EQ(robotPartOfLink("r_forearm"), RobotPart::kRightForearm);
  EXPECT_EQ(robotPartOfLink("r_elbow_1"), RobotPart::kRightForearm);
  EXPECT_EQ(robotPartOfLink("l_upper_arm"), RobotPart::kLeftUpperArm);
  EXPECT_EQ(robotPartOfLink("l_shoulder_2"), RobotPart::kLeftUpperArm);
  EXPECT_EQ(robotPartOfLink("chest"), RobotPart::kTorso);
  EXPECT_EQ(robotPartOfLink("torso_1"), RobotPart::kTorso);
  EXPECT_EQ(robotPartOfLink("neck_2"), RobotPart::kHead);
  EXPECT_EQ(robotPartOfLink("l_eye"), RobotPart::kHead);
  EXPECT_EQ(robotPartOfLink("eyes_tilt_link"), RobotPart::kHead);
  EXPECT_EQ(robotPartOfLink("l_eye_camera"), RobotPart::kHead);
  EXPECT_FALSE(robotPartOfLink("something_else").has_value());
}

// A robot whose links do not follow the naming rule: its profile's `parts` assigns them; a
// listed link's part wins over the rule's.
TEST(LinkNames, AProfilesPartsAssignLinksTheRuleDoesNotKnow) {
  core::kinematics::RobotModel robot;
  for (const char* name : {"gripper_base", "l_hand", "base_plate"}) {
    core::kinematics::Link l;
    l.name = name;
    core::kinematics::Geometry g;
    g.type = core::kinematics::GeometryType::kBox;
    g.size = Eigen::Vector3d(0.1, 0.1, 0.1);
    l.collisions.push_back(g);
    robot.links.push_back(l);
  }
  const auto by_rule = robotShapes(robot);
  ASSERT_EQ(by_rule.size(), 1u) << "only l_hand follows the rule";
  EXPECT_EQ(by_rule[0].part, RobotPart::kLeftHand);
  const LinkParts parts = {{"gripper_base", RobotPart::kRightHand},
                           {"l_hand", RobotPart::kLeftForearm}};
  const auto shapes = robotShapes(robot, parts);
  ASSERT_EQ(shapes.size(), 2u) << "base_plate is in no part";
  EXPECT_EQ(shapes[0].part, RobotPart::kRightHand);
  EXPECT_EQ(shapes[0].link, 0);
  EXPECT_EQ(shapes[1].part, RobotPart::kLeftForearm);
  EXPECT_EQ(shapes[1].link, 1);
}

// A collision mesh the clearance cannot read stops it with the file's name: skipping the
// shape would make every distance to that link too large, silently.
TEST(LinkNames, AnUnreadableCollisionMeshIsAnErrorNamingItNotASkippedShape) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "bad_mesh";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "l_hand.stl").string();
  std::ofstream(path) << "solid nothing here\nfacet normal\n";  // not an STL assimp can read
  core::kinematics::RobotModel robot;
  core::kinematics::Link l;
  l.name = "l_hand";
  core::kinematics::Geometry g;
  g.type = core::kinematics::GeometryType::kMesh;
  g.mesh_path = path;
  g.mesh_scale = Eigen::Vector3d::Ones();
  l.collisions.push_back(g);
  robot.links.push_back(l);
  try {
    robotShapes(robot);
    ADD_FAILURE() << "expected core::InputError for " << path << ", got shapes";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  g.mesh_path = (dir / "missing.obj").string();
  robot.links[0].collisions[0] = g;
  EXPECT_THROW(robotShapes(robot), core::InputError);
}

TEST(Probe, MinimumPerPartPairOverShapes) {
  // Two boxes on link 0 (l_hand) and one on link 1 (torso).
  std::vector<RobotShape> shapes;
  auto b1 = box({0.1, 0.1, 0.1});
  b1.part = RobotPart::kLeftHand;
  b1.link = 0;
  auto b2 = b1;
  b2.X_LG.translation() = Eigen::Vector3d(0, 0, 0.5);
  auto b3 = box({0.2, 0.2, 0.2});
  b3.part = RobotPart::kTorso;
  b3.link = 1;
  shapes = {b1, b2, b3};
  ClearanceProbe probe(shapes);
  std::vector<Eigen::Isometry3d> X_WL(2, Eigen::Isometry3d::Identity());
  X_WL[1].translation() = Eigen::Vector3d(0, 2, 0);
  std::array<Capsule, core::kNumHumanParts> human;
  for (int h = 0; h < core::kNumHumanParts; ++h)  // capsules far away along +x
    human[h] = cap({1.0 + h, 0, 0}, {1.0 + h, 0, 0.2}, 0.05);
  human[static_cast<int>(HumanPart::kLeftHand)] = cap({0.3, 0, 0.5}, {0.3, 0, 0.6}, 0.05);
  probe.update(1.5, X_WL, human);
  const auto& s = probe.sample(RobotPart::kLeftHand, HumanPart::kLeftHand);
  EXPECT_TRUE(s.valid);
  EXPECT_DOUBLE_EQ(s.t, 1.5);
  EXPECT_NEAR(s.distance, 0.3 - 0.05 - 0.05, kTol);  // nearest is the upper box
  EXPECT_NEAR(s.p_W_robot.x(), 0.05, 1e-6);          // on the face of the upper box
  EXPECT_GE(s.p_W_robot.z(), 0.5 - 1e-6);
  const auto& torso = probe.sample(RobotPart::kTorso, HumanPart::kHead);
  EXPECT_NEAR(torso.distance, std::sqrt(0.9 * 0.9 + 1.9 * 1.9) - 0.05, kTol);
  EXPECT_FALSE(probe.sample(RobotPart::kHead, HumanPart::kHead).valid);
  EXPECT_EQ(probe.minimum().robot, RobotPart::kLeftHand);
  EXPECT_EQ(probe.minimum().human, HumanPart::kLeftHand);
}

}  // namespace
}  // namespace ppsbed::sim::clearance

namespace ppsbed::sim::clearance {
namespace {

TEST(CapsuleHull, ConvexHullOfACubeIsTheCube) {
  // A mesh shape given as the 8 corners of a cube must measure like the box.
  RobotShape hull;
  hull.type = GeometryType::kMesh;
  for (int i = 0; i < 8; ++i)
    hull.hull.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.2 : -0.2, i & 4 ? 0.3 : -0.3);
  const auto d = shapeCapsuleDistance(hull, Eigen::Isometry3d::Identity(),
                                      cap({0.2, 0.25, 0.35}, {0.4, 0.25, 0.35}, 0.02));
  EXPECT_NEAR(d.distance, std::sqrt(0.1 * 0.1 + 0.05 * 0.05 + 0.05 * 0.05) - 0.02, kTol);
}

}  // namespace
}  // namespace ppsbed::sim::clearance
