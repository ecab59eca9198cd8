#include "core/perception/stereo/limb_constraints.hpp"

namespace ppsbed::core::stereo {
namespace {

constexpr int idx(Keypoint k) { return static_cast<int>(k); }

// Returns true if the limb parent → child was corrected.
bool constrainLimb(std::array<Keypoint3D, kNumKeypoints>& pts, Keypoint parent, Keypoint child,
                   const LimbRange& range, double extra,
                   std::array<bool, kNumKeypoints>& corrected) {
  Keypoint3D& p = pts[idx(parent)];
  Keypoint3D& c = pts[idx(child)];
  if (!p.valid || !c.valid) return false;
  const Eigen::Vector3d limb = c.p_R - p.p_R;
  const double length = limb.norm();
  if (length >= range.min && length <= range.max) return false;
  corrected[idx(child)] = true;
  if (!(length > 1e-9)) {
    c.valid = false;
    return true;
  }
  c.p_R = p.p_R + (range.nominal + extra) / length * limb;
  return true;
}

}  // namespace

int applyLimbConstraints(std::array<Keypoint3D, kNumKeypoints>& pts,
                         const LimbConstraintParams& params,
                         std::array<bool, kNumKeypoints>& corrected) {
  corrected.fill(false);
  if (!params.enabled) return 0;
  int n = 0;
  Keypoint3D& ls = pts[idx(Keypoint::kLeftShoulder)];
  Keypoint3D& rs = pts[idx(Keypoint::kRightShoulder)];
  if (ls.valid && rs.valid) {
    const Eigen::Vector3d centre = 0.5 * (ls.p_R + rs.p_R);
    const Eigen::Vector3d half = rs.p_R - centre;
    const double length = half.norm();
    if (length < kShoulderToCentre.min || length > kShoulderToCentre.max) {
      ++n;
      corrected[idx(Keypoint::kLeftShoulder)] = corrected[idx(Keypoint::kRightShoulder)] = true;
      if (length > 1e-9) {
        const Eigen::Vector3d h = kShoulderToCentre.nominal / length * half;
        rs.p_R = centre + h;
        ls.p_R = centre - h;
      } else {
        ls.valid = rs.valid = false;
      }
    }
  }
  using K = Keypoint;
  n += constrainLimb(pts, K::kLeftShoulder, K::kLeftHip, kShoulderToHip, 0.0, corrected);
  n += constrainLimb(pts, K::kRightShoulder, K::kRightHip, kShoulderToHip, 0.0, corrected);
  n += constrainLimb(pts, K::kLeftShoulder, K::kLeftElbow, kUpperArm, 0.0, corrected);
  n += constrainLimb(pts, K::kRightShoulder, K::kRightElbow, kUpperArm, 0.0, corrected);
  n += constrainLimb(pts, K::kLeftElbow, K::kLeftHand, kForearm, params.hand_beyond_wrist_m,
                     corrected);
  n += constrainLimb(pts, K::kRightElbow, K::kRightHand, kForearm, params.hand_beyond_wrist_m,
                     corrected);
  n += constrainLimb(pts, K::kLeftHip, K::kLeftKnee, kThigh, 0.0, corrected);
  n += constrainLimb(pts, K::kRightHip, K::kRightKnee, kThigh, 0.0, corrected);
  n += constrainLimb(pts, K::kLeftKnee, K::kLeftAnkle, kShin, 0.0, corrected);
  n += constrainLimb(pts, K::kRightKnee, K::kRightAnkle, kShin, 0.0, corrected);
  return n;
}

}  // namespace ppsbed::core::stereo
