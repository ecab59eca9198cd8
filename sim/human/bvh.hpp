#pragma once
// A BVH motion clip (read by assimp) retargeted onto the mannequin's skeleton.
//
// Axes: BVH is Y-up facing +Z (CMU), so x_H = z, y_H = x, z_H = y. Retargeting by bone
// directions: with G_b(t) the global rotation of the clip's bone b that plays joint j,
//   R_HC_j(t) = G_b(t) · G_b(rest)ᵀ · C_j,
// where C_j is the smallest rotation taking the mannequin's neutral bone direction to the
// clip's rest bone direction (limbs; the identity for the trunk), so the mannequin's limbs
// point where the clip's limbs point and the rest pose (T-pose for CMU) maps correctly.
// The root translation is scaled by (mannequin leg length / clip leg length), or `scale`
// if given; its horizontal position at the first frame sits at H's origin, and its height
// is set so that the lower ankle is at its bind-pose height in the first frame.
#include <string>
#include <vector>

#include "sim/human/bone_map.hpp"
#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

struct BvhClip {
  std::string source;
  int frames = 0;
  double frame_time = 0.0;  // s
  double scale = 1.0;       // clip units → m
  // Per frame: the mannequin's joint rotations and pelvis offset (H, m).
  std::vector<std::array<Eigen::Quaterniond, kNumJoints>> q;
  std::vector<Eigen::Vector3d> pelvis_offset_H;
  double duration() const { return frames > 1 ? (frames - 1) * frame_time : 0.0; }
};

// Loads and retargets. `bone_map_path` empty = the CMU map. scale <= 0: automatic.
// A missing file, a clip without frames, a map naming unknown bones: ConfigError.
BvhClip loadBvh(const std::string& path, const SkeletonModel& skeleton,
                const std::string& bone_map_path, double scale);

// The pose of the clip at clip time tc (s, clamped to the clip or wrapped if `loop`);
// frames are blended (slerp) between samples. Sets q and pelvis_offset_H only.
void bvhPose(const BvhClip& clip, double tc, bool loop, HumanPose& pose);

}  // namespace ppsbed::sim::human
