#include "core/perception/stereo/skeleton_distance.hpp"

#include <gtest/gtest.h>

namespace st = ppsbed::core::stereo;
using ppsbed::core::Keypoint;

// Closed forms: a point beside a segment, beyond its end, over a triangle's face and
// beyond one of its edges.
TEST(SkeletonDistance, SegmentAndTriangleClosedForms) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(st::distanceToSegment({0.5, 0.3, 0}, a, b), 0.3, 1e-12);
  EXPECT_NEAR(st::distanceToSegment({1.3, 0.4, 0}, a, b), 0.5, 1e-12);  // from the end b
  EXPECT_NEAR(st::distanceToSegment({0.2, 0.2, 0.2}, a, a), std::sqrt(0.12), 1e-12);
  EXPECT_NEAR(st::distanceToTriangle({0.2, 0.2, 0.7}, a, b, c), 0.7, 1e-12);       // over the face
  EXPECT_NEAR(st::distanceToTriangle({0.2, -0.3, 0.4}, a, b, c), 0.5, 1e-12);      // beside a–b
  EXPECT_NEAR(st::distanceToTriangle({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-12);  // off b–c
  EXPECT_NEAR(st::distanceToTriangle({0.5, 0.5, 1}, a, b, b), std::hypot(0.5, 1.0), 1e-12);
}

// A standing person facing +x: a point on the chest's plane is on the skeleton, one 0.1 m
// in front of the forearm is 0.1 m off it, one in the room 1 m in front of the trunk is 1 m.
TEST(SkeletonDistance, OnTheTrunkBesideAnArmAndInTheRoom) {
  std::array<Eigen::Vector3d, ppsbed::core::kNumKeypoints> k;
  auto set = [&](Keypoint key, double y, double z) { k[static_cast<int>(key)] = {0, y, z}; };
  set(Keypoint::kHead, 0, 1.6);
  set(Keypoint::kLeftShoulder, 0.2, 1.4);
  set(Keypoint::kRightShoulder, -0.2, 1.4);
  set(Keypoint::kLeftElbow, 0.25, 1.1);
  set(Keypoint::kRightElbow, -0.25, 1.1);
  set(Keypoint::kLeftHand, 0.25, 0.8);
  set(Keypoint::kRightHand, -0.25, 0.8);
  set(Keypoint::kLeftHip, 0.15, 0.9);
  set(Keypoint::kRightHip, -0.15, 0.9);
  set(Keypoint::kLeftKnee, 0.15, 0.5);
  set(Keypoint::kRightKnee, -0.15, 0.5);
  set(Keypoint::kLeftAnkle, 0.15, 0.1);
  set(Keypoint::kRightAnkle, -0.15, 0.1);
  EXPECT_NEAR(st::distanceToSkeleton(k, {0, 0, 1.2}), 0.0, 1e-12);        // mid-chest
  EXPECT_NEAR(st::distanceToSkeleton(k, {0.1, 0.25, 0.95}), 0.1, 1e-12);  // before the forearm
  EXPECT_NEAR(st::distanceToSkeleton(k, {1.0, 0, 1.2}), 1.0, 1e-12);
}
