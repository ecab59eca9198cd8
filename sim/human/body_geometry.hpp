#pragma once
// Helpers shared by the body loaders: the bone segment of each joint (for skinning
// weights), skinning weights from a bind-pose mesh, capsule fitting, per-part colours.
#include <Eigen/Core>
#include <array>
#include <initializer_list>
#include <vector>

#include "sim/human/mannequin.hpp"
#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

// The segment a joint's bone occupies in the bind pose (H, m): joint → child joint, or to
// a site for end bones (head → head_top, wrist → hand tip, ankle → toe). The pelvis bone
// spans the hip line and the pelvis → spine segment; `b2` is the second segment (or = a).
struct BoneSegment {
  Eigen::Vector3d a, b, a2, b2;
};
std::array<BoneSegment, kNumJoints> boneSegments(const SkeletonModel& model);

// Linear-blend-skinning weights of a bind-pose mesh. Each vertex first goes to one chain:
// an arm if it lies on its side, not above the shoulder (projection on the upper arm
// ≥ −1 cm) and within `arm_radius` of the arm's polyline; else a leg if it lies on its side
// below the hip joints (by 3 % of the height); else the trunk (pelvis … head). Within the
// chain it goes to the nearest bone segment. The one-hot weights are then diffused over the
// mesh's edges (`smoothing_iterations` steps of w ← (w + mean of neighbours)/2; vertices at
// the same position are welded first, so UV seams do not crack), and the 4 largest kept.
// Deterministic. Lengths in m.
std::vector<VertexInfluences> skinWeights(const std::vector<Eigen::Vector3f>& positions,
                                          const std::vector<std::uint32_t>& indices,
                                          const SkeletonModel& model, double arm_radius,
                                          int smoothing_iterations);

// Capsule radius fitted to the vertices of some bones: the `percentile` (0..1) of their
// distances to the segment [a, b]. Only vertices whose dominant bone is in `joints`.
double fitCapsuleRadius(const std::vector<Eigen::Vector3f>& positions,
                        const std::vector<VertexInfluences>& influences,
                        std::initializer_list<Joint> joints, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, double percentile);

// Fits the 13 capsules of `model` (bind pose) to a body mesh and its weights: limbs from
// joint to joint, hands from the wrist towards the hand tip, head and torso on their
// vertical axes, each radius the 80th percentile of its bones' vertex distances, ends
// pulled in by a fraction of the radius where a cap would stick out (head top, hand tip,
// torso ends). `model.height`, joints and sites must be set.
void fitBodyCapsules(SkeletonModel& model, const std::vector<Eigen::Vector3f>& positions,
                     const std::vector<VertexInfluences>& influences);

// Albedo per vertex from its dominant bone and smooth garment lines: shirt with short
// sleeves and a round collar, trousers from a belt line, shoes below the ankles, hair on
// the top and back of the head, skin elsewhere.
std::vector<Eigen::Vector3f> bodyColors(const std::vector<Eigen::Vector3f>& positions,
                                        const std::vector<VertexInfluences>& influences,
                                        const SkeletonModel& model);

// Distance from a point to the segment [a, b].
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b);

}  // namespace ppsbed::sim::human
