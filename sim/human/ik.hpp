#pragma once
// Analytic two-link IK on the mannequin's skeleton, frame W, metres.
//
// A chain is (root joint r, middle joint m, end point E): r's canonical frame turns freely,
// m bends about one axis e (fixed in m's canonical frame), E is rigid in m's frame (the
// joints between are held). With a = p_m − p_r and b = E − p_m in m's frame,
//   |a + R(e, δ) b|² = |a|² + |b|² + 2 (A cos δ + B sin δ + C)
// gives the bend δ for the distance |target − p_r| in closed form; then r turns by the
// smallest rotation that points r→E at the target, and swivels about that line so that m
// stays as close as possible to where it was (so the solution is continuous with the pose
// it starts from). Unreachable targets (too far or too near): the limb goes as far as it
// can and `reached` is false.
//   arm:  r = shoulder, m = elbow (flexion about −y), E = wrist (the hand keypoint)
//   head: r = spine,    m = neck (flexion about +y),  E = nose (the head keypoint)
#include <Eigen/Core>

#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

enum class IkChain { kLeftArm, kRightArm, kHead };

struct IkResult {
  bool reached = false;  // end point within kIkTolerance of the target
  double miss = 0.0;     // m, |E − target| after solving
};
inline constexpr double kIkTolerance = 1e-4;  // m

// Solves in place: changes pose.q of the chain's root and middle joints. `state` is
// scratch (filled with the final pose's forward kinematics).
IkResult solveIk(const SkeletonModel& model, IkChain chain, const Eigen::Vector3d& p_W_target,
                 HumanPose& pose, SkeletonState& state);

// The chain's end point (keypoint) in W for a computed state.
Eigen::Vector3d ikEndPoint(const SkeletonModel& model, IkChain chain, const SkeletonState& state);

}  // namespace ppsbed::sim::human
