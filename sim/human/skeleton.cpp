#include "sim/human/skeleton.hpp"

#include <cmath>

namespace ppsbed::sim::human {

std::optional<Joint> jointFromName(std::string_view name) {
  for (int i = 0; i < kNumJoints; ++i)
    if (kJointNames[i] == name) return static_cast<Joint>(i);
  return std::nullopt;
}

core::HumanPart partOfJoint(Joint j) {
  using core::HumanPart;
  switch (j) {
    case Joint::kPelvis:
    case Joint::kSpine:
    case Joint::kChest:
      return HumanPart::kTorso;
    case Joint::kNeck:
      return HumanPart::kNeck;
    case Joint::kHead:
      return HumanPart::kHead;
    case Joint::kLeftShoulder:
      return HumanPart::kLeftUpperArm;
    case Joint::kLeftElbow:
      return HumanPart::kLeftForearm;
    case Joint::kLeftWrist:
      return HumanPart::kLeftHand;
    case Joint::kRightShoulder:
      return HumanPart::kRightUpperArm;
    case Joint::kRightElbow:
      return HumanPart::kRightForearm;
    case Joint::kRightWrist:
      return HumanPart::kRightHand;
    case Joint::kLeftHip:
      return HumanPart::kLeftThigh;
    case Joint::kLeftKnee:
    case Joint::kLeftAnkle:
      return HumanPart::kLeftShank;
    case Joint::kRightHip:
      return HumanPart::kRightThigh;
    case Joint::kRightKnee:
    case Joint::kRightAnkle:
      return HumanPart::kRightShank;
  }
  return HumanPart::kTorso;
}

void forwardKinematics(const SkeletonModel& m, const HumanPose& pose, SkeletonState& s) {
  std::array<Eigen::Vector3d, kNumJoints> p_H;
  std::array<Eigen::Matrix3d, kNumJoints> R_HC;
  for (int j = 0; j < kNumJoints; ++j) {
    const int parent = kJointParent[j];
    if (parent < 0) {
      p_H[j] = m.bind[j] + pose.pelvis_offset_H;
      R_HC[j] = pose.q[j].toRotationMatrix();
    } else {
      p_H[j] =
          p_H[parent] + R_HC[parent] * (m.R_bind_to_neutral[parent] * (m.bind[j] - m.bind[parent]));
      R_HC[j] = R_HC[parent] * pose.q[j].toRotationMatrix();
    }
  }
  const Eigen::Matrix3d R_WH = pose.X_WH.linear();
  for (int j = 0; j < kNumJoints; ++j) {
    s.p_WJ[j] = pose.X_WH * p_H[j];
    s.R_WC[j] = R_WH * R_HC[j];
    const Eigen::Matrix3d R = s.R_WC[j] * m.R_bind_to_neutral[j];
    s.skin[j].linear() = R;
    s.skin[j].translation() = s.p_WJ[j] - R * m.bind[j];
    s.skin[j].makeAffine();
  }
}

Eigen::Vector3d sitePosition(const SkeletonModel& m, const SkeletonState& s, Site site) {
  const int i = static_cast<int>(site);
  return s.skin[idx(kSiteJoint[i])] * m.sites[i];
}

void keypoints(const SkeletonModel& m, const SkeletonState& s,
               std::array<Eigen::Vector3d, core::kNumKeypoints>& p) {
  using core::Keypoint;
  auto at = [&](Keypoint k, Joint j) { p[static_cast<int>(k)] = s.p_WJ[idx(j)]; };
  p[static_cast<int>(Keypoint::kHead)] = sitePosition(m, s, Site::kNose);
  p[static_cast<int>(Keypoint::kLeftShoulder)] = sitePosition(m, s, Site::kLeftShoulderKeypoint);
  p[static_cast<int>(Keypoint::kRightShoulder)] = sitePosition(m, s, Site::kRightShoulderKeypoint);
  at(Keypoint::kLeftElbow, Joint::kLeftElbow);
  at(Keypoint::kRightElbow, Joint::kRightElbow);
  at(Keypoint::kLeftHand, Joint::kLeftWrist);
  at(Keypoint::kRightHand, Joint::kRightWrist);
  p[static_cast<int>(Keypoint::kLeftHip)] = sitePosition(m, s, Site::kLeftHipKeypoint);
  p[static_cast<int>(Keypoint::kRightHip)] = sitePosition(m, s, Site::kRightHipKeypoint);
  at(Keypoint::kLeftKnee, Joint::kLeftKnee);
  at(Keypoint::kRightKnee, Joint::kRightKnee);
  at(Keypoint::kLeftAnkle, Joint::kLeftAnkle);
  at(Keypoint::kRightAnkle, Joint::kRightAnkle);
}

void capsules(const SkeletonModel& m, const SkeletonState& s,
              std::array<Capsule, core::kNumHumanParts>& out) {
  for (int i = 0; i < core::kNumHumanParts; ++i) {
    const auto& c = m.capsules[i];
    const auto& X = s.skin[idx(c.joint)];
    out[i].p_Wa = X * c.a_bind;
    out[i].p_Wb = X * c.b_bind;
    out[i].radius = c.radius;
  }
}

HumanPose bindPose(const SkeletonModel& m) {
  HumanPose pose;
  for (int j = 0; j < kNumJoints; ++j) {
    const int p = kJointParent[j];
    const Eigen::Matrix3d R_HCj = m.R_bind_to_neutral[j].transpose();
    const Eigen::Matrix3d R_HCp =
        p >= 0 ? Eigen::Matrix3d(m.R_bind_to_neutral[p].transpose()) : Eigen::Matrix3d::Identity();
    pose.q[j] = Eigen::Quaterniond(R_HCp.transpose() * R_HCj).normalized();
  }
  return pose;
}

namespace {
// × body height; see placeKeypointSites() in the header for where they come from.
constexpr double kShoulderKeypointMedial = 0.0050;
constexpr double kShoulderKeypointUp = 0.0134;
constexpr double kHipKeypointLateral = 0.0019;
constexpr double kHipKeypointUp = 0.0099;
}  // namespace

void placeKeypointSites(SkeletonModel& m) {
  const double H = m.height;
  auto site = [&](Site s) -> Eigen::Vector3d& { return m.sites[static_cast<int>(s)]; };
  for (double sg : {1.0, -1.0}) {
    const bool left = sg > 0;
    const LimbJoints limb = limbJoints(left);
    site(left ? Site::kLeftShoulderKeypoint : Site::kRightShoulderKeypoint) =
        m.bind[idx(limb.shoulder)] +
        Eigen::Vector3d(0, -sg * kShoulderKeypointMedial * H, kShoulderKeypointUp * H);
    site(left ? Site::kLeftHipKeypoint : Site::kRightHipKeypoint) =
        m.bind[idx(limb.hip)] +
        Eigen::Vector3d(0, sg * kHipKeypointLateral * H, kHipKeypointUp * H);
  }
}

void computeNeutralRotations(SkeletonModel& m) {
  for (auto& R : m.R_bind_to_neutral) R.setIdentity();
  const double s = std::sin(kArmAbduction), c = std::cos(kArmAbduction);
  auto align = [&](Joint j, Joint child, const Eigen::Vector3d& dir) {
    const Eigen::Vector3d d = m.bind[idx(child)] - m.bind[idx(j)];
    m.R_bind_to_neutral[idx(j)] = Eigen::Quaterniond::FromTwoVectors(d, dir).toRotationMatrix();
  };
  const Eigen::Vector3d left_down(0.0, s, -c), right_down(0.0, -s, -c);
  align(Joint::kLeftShoulder, Joint::kLeftElbow, left_down);
  align(Joint::kLeftElbow, Joint::kLeftWrist, left_down);
  align(Joint::kRightShoulder, Joint::kRightElbow, right_down);
  align(Joint::kRightElbow, Joint::kRightWrist, right_down);
  m.R_bind_to_neutral[idx(Joint::kLeftWrist)] = m.R_bind_to_neutral[idx(Joint::kLeftElbow)];
  m.R_bind_to_neutral[idx(Joint::kRightWrist)] = m.R_bind_to_neutral[idx(Joint::kRightElbow)];
}

}  // namespace ppsbed::sim::human
