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
  // (y, z) of each keypoint in kKeypointNames' order: head, shoulders, elbows, hands, hips,
  // knees, ankles (left first).
  const std::array<std::array<double, 2>, ppsbed::core::kNumKeypoints> yz = {{{0, 1.6},
                                                                              {0.2, 1.4},
                                                                              {-0.2, 1.4},
                                                                              {0.25, 1.1},
                                                                              {-0.25, 1.1},
                                                                              {0.25, 0.8},
                                                                              {-0.25, 0.8},
                                                                              {0.15, 0.9},
                                                                              {-0.15, 0.9},
                                                                              {0.15, 0.5},
                                                                              {-0.15, 0.5},
                                                                              {0.15, 0.1},
                                                                              {-0.15, 0.1}}};
  std::array<Eigen::Vector3d, ppsbed::core::kNumKeypoints> k;
  for (int i = 0; i < ppsbed::core::kNumKeypoints; ++i) k[i] = {0, yz[i][0], yz[i][1]};
  ASSERT_EQ(std::string(ppsbed::core::kKeypointNames[5]), "l_hand");
  EXPECT_NEAR(st::distanceToSkeleton(k, {0, 0, 1.2}), 0.0, 1e-12);        // mid-chest
  EXPECT_NEAR(st::distanceToSkeleton(k, {0.1, 0.25, 0.95}), 0.1, 1e-12);  // before the forearm
  EXPECT_NEAR(st::distanceToSkeleton(k, {1.0, 0, 1.2}), 1.0, 1e-12);
}
