#pragma once
// How far a point lies from a person's skeleton: its limbs (kLimbPriors: the trunk's sides
// and widths, the neck, arms and legs, as segments between keypoints) and the trunk's two
// triangles (shoulders and hips). A perceived keypoint that is far from its own truth but
// near the skeleton lies on the person — another part, mislabelled — and is still an
// obstacle where the person is; one far from the whole skeleton lies on something else
// (the robot, the table, the room).
#include <Eigen/Core>
#include <array>

#include "core/msg/messages.hpp"

namespace ppsbed::core::stereo {

// Distance (m) from p_R to the nearest segment or trunk triangle of the skeleton whose
// keypoint positions are p_R_keypoints (every keypoint used, seen or not).
double distanceToSkeleton(const std::array<Eigen::Vector3d, kNumKeypoints>& p_R_keypoints,
                          const Eigen::Vector3d& p_R);

// Distance from p to the segment a–b and to the triangle a–b–c (a degenerate one: its edges).
double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);
double distanceToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace ppsbed::core::stereo
