// The plausibility stage on synthetic skeletons: a person 1.5 m in front of the eyes, built in
// the left camera frame, whose limb lengths are known by construction. Each test breaks one
// thing (a depth from the background, a limb, a jump, a border) and checks that exactly
// that keypoint goes, for that reason, and that nothing else moves.
#include "core/perception/stereo/plausibility.hpp"

#include <gtest/gtest.h>

#include "core/kinematics/robot_model.hpp"
#include "core/perception/stereo/self_model.hpp"
#include "scene_fixtures.hpp"

namespace st = ppsbed::core::stereo;
namespace t = ppsbed::test;
using ppsbed::core::CameraIntrinsics;
using ppsbed::core::Keypoint;
using ppsbed::core::Keypoints2D;
using ppsbed::core::Skeleton3D;

namespace {

constexpr double kDt = 1.0 / 30.0;
constexpr int I(Keypoint k) { return static_cast<int>(k); }

struct Rig {
  CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  st::Rectifier rect;
  cv::Mat disparity = cv::Mat(240, 320, CV_32FC1, cv::Scalar(0));
  Rig() {
    t::icubEyePoses(0.0, 0.0, 0.0, X_RCl, X_RCr);
    EXPECT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  }
};

// The upper body in the left camera frame (x right, y down, z forward; the person's left is
// the image's right): shoulders 0.34 m apart, upper arms 0.275 m, forearms 0.256 m, hips
// 0.18 m apart, 0.506 m below the shoulders, the nose 0.282 m from each shoulder.
std::array<Eigen::Vector3d, ppsbed::core::kNumKeypoints> personInCamera(double z = 1.5) {
  std::array<Eigen::Vector3d, ppsbed::core::kNumKeypoints> p{};
  p[I(Keypoint::kHead)] = {0.0, -0.22, z - 0.05};
  p[I(Keypoint::kLeftShoulder)] = {0.17, 0.0, z};
  p[I(Keypoint::kRightShoulder)] = {-0.17, 0.0, z};
  p[I(Keypoint::kLeftElbow)] = {0.22, 0.27, z};
  p[I(Keypoint::kRightElbow)] = {-0.22, 0.27, z};
  p[I(Keypoint::kLeftHand)] = {0.24, 0.52, z - 0.05};
  p[I(Keypoint::kRightHand)] = {-0.24, 0.52, z - 0.05};
  p[I(Keypoint::kLeftHip)] = {0.09, 0.5, z};
  p[I(Keypoint::kRightHip)] = {-0.09, 0.5, z};
  return p;  // knees and ankles: below the image, left out
}

struct Frame {
  Skeleton3D raw;
  Keypoints2D kp;
};

// The frame of a skeleton given in the camera frame: 3D in R, 2D its projection.
Frame frameOf(const Rig& rig, const std::array<Eigen::Vector3d, ppsbed::core::kNumKeypoints>& p_C,
              double time) {
  Frame f;
  f.raw.t = f.kp.t = time;
  for (int k = 0; k < I(Keypoint::kLeftKnee); ++k) {
    const Eigen::Vector3d p_R = rig.X_RCl * p_C[k];
    f.raw.points[k] = {p_R, true};
    f.kp.points[k] = {t::project(rig.k, rig.X_RCl, p_R), 1.0, true};
  }
  return f;
}

// Feeds `n` frames of the same skeleton, from time 0; returns the next frame's time.
double learn(st::PlausibilityGate& gate, const Rig& rig, int n, st::PlausibilityCounts& counts) {
  const auto p = personInCamera();
  for (int i = 0; i < n; ++i) {
    Frame f = frameOf(rig, p, i * kDt);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  }
  return n * kDt;
}

// The hips out of view (not measured this frame).
void hideHips(Frame& f) {
  f.raw.points[I(Keypoint::kLeftHip)].valid = f.raw.points[I(Keypoint::kRightHip)].valid = false;
}

// The only dropped keypoint of a frame, or −1 (−2 if several).
int onlyDropped(const Skeleton3D& raw) {
  int found = -1;
  for (int k = 0; k < I(Keypoint::kLeftKnee); ++k)
    if (!raw.points[k].valid) found = found == -1 ? k : -2;
  return found;
}

}  // namespace

TEST(Plausibility, AConsistentPersonPassesUntouchedAndItsLimbsAreLearned) {
  Rig rig;
  st::PlausibilityGate gate(st::PlausibilityParams{});
  st::PlausibilityCounts counts;
  const auto p = personInCamera();
  for (int i = 0; i < 20; ++i) {
    Frame f = frameOf(rig, p, i * kDt);
    const Skeleton3D before = f.raw;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k) {
      EXPECT_EQ(f.raw.points[k].valid, before.points[k].valid) << k;
      EXPECT_EQ(f.raw.points[k].p_R, before.points[k].p_R) << k;
    }
  }
  EXPECT_EQ(counts.total(), 0);
  // The learned lengths are the skeleton's (its construction above).
  EXPECT_NEAR(gate.learnedLength(st::Limb::kShoulderWidth), 0.34, 1e-9);
  EXPECT_NEAR(gate.learnedLength(st::Limb::kLeftUpperArm), std::hypot(0.05, 0.27), 1e-9);
  EXPECT_NEAR(gate.learnedLength(st::Limb::kRightForearm),
              std::sqrt(0.02 * 0.02 + 0.25 * 0.25 + 0.05 * 0.05), 1e-9);
  EXPECT_NEAR(gate.learnedLength(st::Limb::kLeftTrunk), std::hypot(0.08, 0.5), 1e-9);
  EXPECT_LT(gate.learnedLength(st::Limb::kLeftThigh), 0.0);  // never seen
}

TEST(Plausibility, AHandWithTheBackgroundsDepthIsDropped) {
  Rig rig;
  st::PlausibilityGate gate(st::PlausibilityParams{});
  st::PlausibilityCounts counts;
  const double t0 = learn(gate, rig, 3, counts);
  auto p = personInCamera();
  p[I(Keypoint::kRightHand)] *= 3.0 / p[I(Keypoint::kRightHand)].z();  // same pixel, 3 m away
  Frame f = frameOf(rig, p, t0);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), I(Keypoint::kRightHand));
  EXPECT_EQ(counts.dropped[static_cast<int>(st::Implausible::kBackground)][I(Keypoint::kRightHand)],
            1);
  EXPECT_EQ(counts.total(), 1);
}

TEST(Plausibility, AForearmLongerThanThisPersonsIsDroppedOnceLearned) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  double time = learn(gate, rig, params.learn_samples, counts);
  const double forearm = gate.learnedLength(st::Limb::kLeftForearm);
  ASSERT_GT(forearm, 0.0);
  // The tolerance: the larger of the two limb terms, plus twice the depth noise at the
  // farther end (the elbow, 1.5 m): 2 z² σ_d / (f' b).
  const double noise =
      2 * 1.5 * 1.5 * params.disparity_noise_px / (rig.rect.focalRect() * rig.rect.baseline());
  const double tolerance =
      noise + std::max(params.limb_tolerance_m, params.limb_tolerance * forearm);
  const auto p0 = personInCamera();
  const Eigen::Vector3d elbow = p0[I(Keypoint::kLeftElbow)];
  const Eigen::Vector3d dir = (p0[I(Keypoint::kLeftHand)] - elbow).normalized();
  // Just inside the tolerance (and slow enough for the speed bound) it passes ...
  auto p = p0;
  p[I(Keypoint::kLeftHand)] = elbow + (forearm + 0.9 * tolerance) * dir;
  Frame ok = frameOf(rig, p, time);
  gate.apply(ok.kp, rig.rect, rig.disparity, ok.raw, counts);
  EXPECT_EQ(onlyDropped(ok.raw), -1);
  // ... beyond it (here pointing at the eyes, to stay in the image), the hand goes for its
  // limb length (checked before its speed).
  p[I(Keypoint::kLeftHand)] =
      elbow + (forearm + 1.5 * tolerance) * Eigen::Vector3d(0, 0.3, -0.95).normalized();
  Frame bad = frameOf(rig, p, time + kDt);
  gate.apply(bad.kp, rig.rect, rig.disparity, bad.raw, counts);
  EXPECT_EQ(onlyDropped(bad.raw), I(Keypoint::kLeftHand));
  EXPECT_EQ(counts.of(st::Implausible::kLimbLength), 1);
}

TEST(Plausibility, WithoutItsElbowAHandIsBoundByTheWholeArm) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, params.learn_samples, counts);
  auto p = personInCamera();
  const Eigen::Vector3d shoulder = p[I(Keypoint::kLeftShoulder)];
  // 0.9 m from the shoulder, towards the eyes: farther than upper arm + forearm (0.53 m)
  // allow.
  p[I(Keypoint::kLeftHand)] = shoulder + 0.9 * Eigen::Vector3d(0.05, 0.3, -0.95).normalized();
  Frame f = frameOf(rig, p, time);
  f.raw.points[I(Keypoint::kLeftElbow)].valid = false;
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_FALSE(f.raw.points[I(Keypoint::kLeftHand)].valid);
  EXPECT_EQ(counts.dropped[static_cast<int>(st::Implausible::kLimbLength)][I(Keypoint::kLeftHand)],
            1);
}

TEST(Plausibility, OneWrongTrunkPointIsOutvotedByTheOthers) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, params.learn_samples, counts);
  auto p = personInCamera();
  // 0.2 m up, at the same depth: its shoulder–hip length changes by more than the trunk's
  // tolerance (12 %, 4 cm at least, + 6.4 cm of depth noise at 1.5 m); of the two largest
  // subsets that agree, the one without it deviates less.
  p[I(Keypoint::kRightShoulder)].y() -= 0.2;
  Frame f = frameOf(rig, p, time);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), I(Keypoint::kRightShoulder));
  EXPECT_EQ(counts.of(st::Implausible::kLimbLength), 1);
}

// A shoulder with the depth of an arm in front of it (the same pixel, 0.3 m nearer than the
// trunk) is occluded. So is one 0.375 m nearer than its twin with the hips out of view and
// the head leaning 0.12 m in: of the three trunk points left the median is the head (1.33 m),
// less than occluder_m behind it, but against the body's depth without it (head and twin:
// 1.415 m) it is 0.29 m in front.
TEST(Plausibility, AShoulderWithTheDepthOfAnArmInFrontOfItIsOccluded) {
  for (bool leaning : {false, true}) {
    Rig rig;
    st::PlausibilityParams params;
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double time = learn(gate, rig, 3, counts);
    auto p = personInCamera();
    if (leaning) p[I(Keypoint::kHead)] *= 1.33 / p[I(Keypoint::kHead)].z();
    p[I(Keypoint::kRightShoulder)] *= leaning ? 0.75 : 0.8;
    Frame f = frameOf(rig, p, time);
    if (leaning) hideHips(f);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    if (!leaning) {
      EXPECT_EQ(onlyDropped(f.raw), I(Keypoint::kRightShoulder));
    }
    EXPECT_FALSE(f.raw.points[I(Keypoint::kRightShoulder)].valid) << leaning;
    EXPECT_EQ(
        counts.dropped[static_cast<int>(st::Implausible::kOccluded)][I(Keypoint::kRightShoulder)],
        1)
        << leaning;
    for (Keypoint k : {Keypoint::kHead, Keypoint::kLeftShoulder})
      EXPECT_TRUE(f.raw.points[I(k)].valid) << ppsbed::core::kKeypointNames[I(k)];
  }
}

TEST(Plausibility, LimbsAreLearnedOnlyWhereTheLeftAndRightTwinsAgree) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  auto p = personInCamera();
  // The left forearm 20 % longer than the right one, on every frame.
  const Eigen::Vector3d elbow = p[I(Keypoint::kLeftElbow)];
  p[I(Keypoint::kLeftHand)] = elbow + 1.2 * (p[I(Keypoint::kLeftHand)] - elbow);
  for (int i = 0; i < 2 * params.learn_samples; ++i) {
    Frame f = frameOf(rig, p, i * kDt);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  }
  EXPECT_LT(gate.learnedLength(st::Limb::kLeftForearm), 0.0);
  EXPECT_LT(gate.learnedLength(st::Limb::kRightForearm), 0.0);
  EXPECT_GT(gate.learnedLength(st::Limb::kLeftUpperArm), 0.0);  // these agree
}

TEST(Plausibility, AJumpFasterThanAHumanIsDroppedUntilTheTrackIsReacquired) {
  Rig rig;
  st::PlausibilityParams params;
  // The speed check alone: a whole body farther than it can have got is body_jump first
  // (ABodyFartherThanItCanHaveGotIsHeldOffUntilItCouldHave).
  params.body_speed_mps = 1000.0;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  double time = learn(gate, rig, 3, counts);
  // Moving at 1 m/s (well below max_speed_mps) passes.
  auto p = personInCamera();
  for (auto& q : p) q.x() += 1.0 * kDt;
  Frame slow = frameOf(rig, p, time);
  gate.apply(slow.kp, rig.rect, rig.disparity, slow.raw, counts);
  EXPECT_EQ(counts.total(), 0);
  // The whole body 0.6 m farther in one frame: every keypoint is too fast (for 4 frames the
  // bound, 2.5 m/s · Δt + 0.06 m, stays below 0.6 m) ...
  for (auto& q : p) q.z() += 0.6;
  for (int i = 1; i <= params.reacquire_frames; ++i) {
    Frame f = frameOf(rig, p, time + i * kDt);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    for (int k = 0; k < I(Keypoint::kLeftKnee); ++k) EXPECT_FALSE(f.raw.points[k].valid) << i;
  }
  EXPECT_EQ(counts.of(st::Implausible::kSpeed), 9 * params.reacquire_frames);
  // ... until reacquire_frames rejections in a row have dropped the references.
  Frame f = frameOf(rig, p, time + (params.reacquire_frames + 1) * kDt);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), -1);
}

// Near the left border a part's true match leaves the right image, and SGBM finds a farther
// one (the padding, the room): at that depth the match is inside, so the depth measured
// alone would pass it. At the body's depth it is not: dropped as outside_image (the
// benchmark's right shoulder 0.63 m away, measured 0.46 m too far, 5 px off in 2D).
TEST(Plausibility, AMatchThatLeavesTheRightImageAtTheBodysDepthIsDropped) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, 3, counts);
  const double fb = rig.rect.focalRect() * rig.rect.baseline(), body_z = 1.5, z = 1.8;
  ASSERT_LT(z, body_z + params.background_m) << "not the background check's case";
  // Between the border distances at which the match leaves the right image at z and at the
  // body's depth.
  const double u = params.image_margin_px + 0.5 * (fb / z + fb / body_z);
  auto p = personInCamera(body_z);
  p[I(Keypoint::kRightHand)] = {(u - rig.k.cx) / rig.k.fx * z, 0.3, z};
  Frame f = frameOf(rig, p, time);
  ASSERT_NEAR(rig.rect.rectifyLeftPixel(f.kp.points[I(Keypoint::kRightHand)].uv_px).x(), u, 0.2);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), I(Keypoint::kRightHand));
  EXPECT_EQ(counts.of(st::Implausible::kOutsideImage), 1);
  // The same hand at a depth nearer than the body's: its own depth decides, as before.
  st::PlausibilityGate gate2(params);
  learn(gate2, rig, 3, counts);
  const double u_near = params.image_margin_px + fb / 1.2 + 0.5;  // inside at 1.2 m
  p = personInCamera(body_z);
  p[I(Keypoint::kRightHand)] = {(u_near - rig.k.cx) / rig.k.fx * 1.2, 0.3, 1.2};
  Frame g = frameOf(rig, p, time);
  st::PlausibilityCounts counts2;
  gate2.apply(g.kp, rig.rect, rig.disparity, g.raw, counts2);
  EXPECT_EQ(counts2.of(st::Implausible::kOutsideImage), 0);
}

TEST(Plausibility, KeypointsAtTheBorderOrWhoseMatchLeavesTheRightImageAreDropped) {
  Rig rig;
  st::PlausibilityGate gate(st::PlausibilityParams{});
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, 3, counts);
  auto p = personInCamera();
  Frame f = frameOf(rig, p, time);
  f.kp.points[I(Keypoint::kHead)].uv_px.x() = 1.0;  // inside the image, in the margin
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), I(Keypoint::kHead));
  // A hand 0.3 m away seen 20 px from the left border: its disparity, f b / z ≈ 58 px,
  // would put its match left of the right image.
  st::PlausibilityGate gate2(st::PlausibilityParams{});
  learn(gate2, rig, 3, counts);
  const double z = 0.3, u = 20.0;
  p = personInCamera();
  p[I(Keypoint::kRightHand)] = {(u - rig.k.cx) / rig.k.fx * z, 0.1, z};
  Frame g = frameOf(rig, p, time);
  gate2.apply(g.kp, rig.rect, rig.disparity, g.raw, counts);
  EXPECT_EQ(onlyDropped(g.raw), I(Keypoint::kRightHand));
  EXPECT_EQ(counts.of(st::Implausible::kOutsideImage), 2);
}

TEST(Plausibility, DisabledItDropsNothing) {
  Rig rig;
  st::PlausibilityParams params;
  params.enabled = false;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  auto p = personInCamera();
  p[I(Keypoint::kRightHand)] *= 3.0;
  Frame f = frameOf(rig, p, 0.0);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), -1);
  EXPECT_EQ(counts.total(), 0);
}

TEST(Plausibility, TimeGoingBackwardsForgetsThePerson) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  learn(gate, rig, params.learn_samples, counts);
  ASSERT_GT(gate.learnedLength(st::Limb::kShoulderWidth), 0.0);
  Frame f = frameOf(rig, personInCamera(2.0), 0.0);  // another person, another place
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_EQ(onlyDropped(f.raw), -1);  // no speed bound from the forgotten track
  EXPECT_LT(gate.learnedLength(st::Limb::kLeftForearm), 0.0);
}

TEST(Plausibility, AHandOnTheOtherArmIsThatArmLabelledTwice) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, params.learn_samples, counts);
  auto p = personInCamera();
  // The right hand 2 cm from the left hand, its elbow unseen: the right arm's reach allows
  // it (0.66 m from the right shoulder), but it lies on the other arm.
  p[I(Keypoint::kRightHand)] = p[I(Keypoint::kLeftHand)] + Eigen::Vector3d(0.02, 0, 0);
  // It moved 0.48 m: 0.3 s later, within the speed bound.
  Frame g = frameOf(rig, p, time + 0.3);
  g.raw.points[I(Keypoint::kRightElbow)].valid = false;
  gate.apply(g.kp, rig.rect, rig.disparity, g.raw, counts);
  EXPECT_EQ(onlyDropped(g.raw), -2);  // the unseen elbow and the hand
  EXPECT_FALSE(g.raw.points[I(Keypoint::kRightHand)].valid);
  EXPECT_EQ(counts.dropped[static_cast<int>(st::Implausible::kDuplicate)][I(Keypoint::kRightHand)],
            1);
}

// The duplicate's hold ends where the other arm is passed at its place (the network's label
// is on that arm, the PPS keeps the part there under its name); not where both hands are
// dropped at one place (nothing would be left there), nor for another reason, nor when off.
TEST(Plausibility, ADuplicateOnTheOtherArmAsPassedEndsItsHold) {
  Rig rig;
  for (const bool on : {true, false}) {
    st::PlausibilityParams params;
    params.duplicate_ends_hold = on;
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    double time = learn(gate, rig, params.learn_samples, counts);
    auto p = personInCamera();
    p[I(Keypoint::kRightHand)] = p[I(Keypoint::kLeftHand)] + Eigen::Vector3d(0.02, 0, 0);
    Frame g = frameOf(rig, p, time + 0.3);
    g.raw.points[I(Keypoint::kRightElbow)].valid = false;
    gate.apply(g.kp, rig.rect, rig.disparity, g.raw, counts);
    ASSERT_FALSE(g.raw.points[I(Keypoint::kRightHand)].valid);
    ASSERT_TRUE(g.raw.points[I(Keypoint::kLeftHand)].valid);
    EXPECT_EQ(gate.endsHold(I(Keypoint::kRightHand)), on) << "on " << on;
    for (int k = 0; k < I(Keypoint::kLeftKnee); ++k) {
      if (k != I(Keypoint::kRightHand)) {
        EXPECT_FALSE(gate.endsHold(k)) << k;
      }
    }
    // Both elbows unseen and both hands at one place: neither arm holds its hand, both go,
    // and neither hold ends (the other arm's nearest passed part, its shoulder, is 0.5 m off).
    time += 0.3 + kDt;
    Frame h = frameOf(rig, p, time);
    h.raw.points[I(Keypoint::kRightElbow)].valid = false;
    h.raw.points[I(Keypoint::kLeftElbow)].valid = false;
    gate.apply(h.kp, rig.rect, rig.disparity, h.raw, counts);
    ASSERT_FALSE(h.raw.points[I(Keypoint::kRightHand)].valid);
    ASSERT_FALSE(h.raw.points[I(Keypoint::kLeftHand)].valid);
    EXPECT_FALSE(gate.endsHold(I(Keypoint::kRightHand)));
    EXPECT_FALSE(gate.endsHold(I(Keypoint::kLeftHand)));
    // A hand dropped for the background's depth ends no hold.
    time += kDt;
    auto q = personInCamera();
    q[I(Keypoint::kRightHand)] *= 3.0 / q[I(Keypoint::kRightHand)].z();  // same pixel, 3 m
    Frame b = frameOf(rig, q, time);
    const int background = counts.of(st::Implausible::kBackground);
    gate.apply(b.kp, rig.rect, rig.disparity, b.raw, counts);
    EXPECT_EQ(counts.of(st::Implausible::kBackground), background + 1);
    EXPECT_FALSE(b.raw.points[I(Keypoint::kRightHand)].valid);
    EXPECT_FALSE(gate.endsHold(I(Keypoint::kRightHand)));
  }
}

TEST(Plausibility, ALoneKeypointThatJumpedIsNotReacquiredUntilItIsHeld) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  double time = learn(gate, rig, params.learn_samples, counts);
  // Only the right shoulder is seen, 1.2 m farther than it was: past reacquire_frames
  // rejections it stays out (the speed bound, 2.5 m/s · Δt + 6 cm, reaches 1.2 m only
  // after 0.46 s; without the anchoring it would be back after 4 frames).
  auto p = personInCamera();
  p[I(Keypoint::kRightShoulder)] *= 2.7 / 1.5;
  for (int i = 0; i < 12; ++i) {
    Frame f = frameOf(rig, p, time += kDt);
    for (int k = 0; k < I(Keypoint::kLeftKnee); ++k)
      if (k != I(Keypoint::kRightShoulder)) f.raw.points[k].valid = false;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    EXPECT_FALSE(f.raw.points[I(Keypoint::kRightShoulder)].valid) << i;
  }
  // The whole person there, in one piece: the shoulder is held by its neighbours again.
  auto q = personInCamera(2.7);
  for (int i = 0; i <= params.reacquire_frames; ++i) {
    Frame f = frameOf(rig, q, time += kDt);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    if (i == params.reacquire_frames) {
      EXPECT_EQ(onlyDropped(f.raw), -1);
    }
  }
}

// The person's own arm crosses in front of its left shoulder (the hips out of view): the
// shoulder takes the arm's depth, 0.28 m from where it was, at the width of this person's
// shoulders from the right one (0.333 m, learned 0.34) but 0.17 m from the nose (learned
// 0.28 m: fails). The nose, 3 cm off its own length to the right shoulder, deviates more from
// the learned lengths than the wrong shoulder does — by lengths alone the head would go, as
// in hand_vs_head at 3.6-5.3 s. It moved 3 cm since the last frame, the shoulder 0.28 m: the
// shoulder goes, for the whole second the arm stays in front of it (its reference is kept
// while it is outvoted), and comes back when the arm has gone.
TEST(Plausibility, AShoulderThatJumpedLosesToTheHeadItDisagreesWith) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  double time = learn(gate, rig, params.learn_samples, counts);
  const auto truth = personInCamera();
  auto p = truth;
  const Eigen::Vector3d R = p[I(Keypoint::kRightShoulder)];
  const Eigen::Vector3d wrong_shoulder(0.05, -0.15, 1.30);
  p[I(Keypoint::kLeftShoulder)] = wrong_shoulder;
  const Eigen::Vector3d head = p[I(Keypoint::kHead)];
  p[I(Keypoint::kHead)] = head + 0.03 * (head - R).normalized();
  ASSERT_NEAR((wrong_shoulder - R).norm(), 0.333, 1e-3);
  ASSERT_NEAR((wrong_shoulder - p[I(Keypoint::kHead)]).norm(), 0.17, 0.01);
  for (int i = 0; i < 30; ++i) {
    Frame f = frameOf(rig, p, time);
    hideHips(f);
    const st::PlausibilityCounts before = counts;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    ASSERT_TRUE(f.raw.points[I(Keypoint::kHead)].valid) << "frame " << i;
    ASSERT_TRUE(f.raw.points[I(Keypoint::kRightShoulder)].valid) << "frame " << i;
    ASSERT_FALSE(f.raw.points[I(Keypoint::kLeftShoulder)].valid) << "frame " << i;
    EXPECT_EQ(
        counts.dropped[static_cast<int>(st::Implausible::kLimbLength)][I(Keypoint::kLeftShoulder)] -
            before.dropped[static_cast<int>(st::Implausible::kLimbLength)]
                          [I(Keypoint::kLeftShoulder)],
        1)
        << "frame " << i;
    time += kDt;
  }
  // The arm gone: the shoulder is back where it was and agrees with both.
  p[I(Keypoint::kLeftShoulder)] = truth[I(Keypoint::kLeftShoulder)];
  Frame f = frameOf(rig, p, time);
  hideHips(f);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  for (Keypoint k : {Keypoint::kHead, Keypoint::kLeftShoulder, Keypoint::kRightShoulder})
    EXPECT_TRUE(f.raw.points[I(k)].valid) << ppsbed::core::kKeypointNames[I(k)];
}

// The left shoulder not seen, the left elbow measured 0.13 m off (on the forearm near the
// hand: the forearm 0.12 m long against the learned 0.26 m, beyond the tolerance of 0.11 m
// at 1.47 m) but within a human's speed of where it was: the hand, where it was, keeps its
// place, and the elbow — the one that moved — goes.
TEST(Plausibility, AnElbowItsShoulderDoesNotHoldDoesNotVetoItsHand) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, params.learn_samples, counts);
  auto p = personInCamera();
  p[I(Keypoint::kLeftElbow)] = {0.23, 0.40, 1.47};
  ASSERT_LT((p[I(Keypoint::kLeftElbow)] - personInCamera()[I(Keypoint::kLeftElbow)]).norm(),
            params.max_speed_mps * kDt + params.speed_margin_m);
  Frame f = frameOf(rig, p, time);
  f.raw.points[I(Keypoint::kLeftShoulder)].valid = false;
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  EXPECT_TRUE(f.raw.points[I(Keypoint::kLeftHand)].valid);
  EXPECT_FALSE(f.raw.points[I(Keypoint::kLeftElbow)].valid);
  EXPECT_EQ(counts.dropped[static_cast<int>(st::Implausible::kLimbLength)][I(Keypoint::kLeftElbow)],
            1);
  EXPECT_EQ(counts.total(), 1);
}

// A hand the network is unsure of (confidence 0.2, below confirm_confidence 0.5) that nothing
// vouches for — its elbow not seen, no track of its own (first seen now) — is a guess: it goes
// as unconfirmed, though it lies within the whole arm's reach. The same hand seen at 0.6
// passes; so does the unsure one held by its elbow at this person's forearm length. (The
// new-track check, which holds every first sighting nothing anchors back one frame, is off:
// ALoneFirstSightingStartsATrackOnlyWhenTheNextFrameSeesItThere tests it.)
TEST(Plausibility, AnUnsureHandWithNothingToVouchForItIsUnconfirmed) {
  Rig rig;
  st::PlausibilityParams params;
  params.new_track_confirm = false;
  const auto p = personInCamera();
  const auto run = [&](double confidence, bool elbow_seen) {
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    for (int i = 0; i < params.learn_samples; ++i) {  // the hands not seen yet: no track
      Frame f = frameOf(rig, p, i * kDt);
      for (Keypoint k : {Keypoint::kLeftHand, Keypoint::kRightHand})
        f.raw.points[I(k)].valid = false;
      gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    }
    Frame f = frameOf(rig, p, params.learn_samples * kDt);
    f.raw.points[I(Keypoint::kRightHand)].valid = false;
    f.kp.points[I(Keypoint::kLeftHand)].confidence = confidence;
    if (!elbow_seen) f.raw.points[I(Keypoint::kLeftElbow)].valid = false;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    return std::pair{f.raw.points[I(Keypoint::kLeftHand)].valid, counts};
  };
  const auto [unsure_alone, c1] = run(0.2, false);
  EXPECT_FALSE(unsure_alone);
  EXPECT_EQ(c1.dropped[static_cast<int>(st::Implausible::kUnconfirmed)][I(Keypoint::kLeftHand)], 1);
  EXPECT_EQ(c1.total(), 1);
  const auto [seen_alone, c2] = run(0.6, false);
  EXPECT_TRUE(seen_alone);
  EXPECT_EQ(c2.total(), 0);
  const auto [unsure_held, c3] = run(0.2, true);
  EXPECT_TRUE(unsure_held);
  EXPECT_EQ(c3.total(), 0);
}

// Its own track does not vouch for an unsure hand: the hand seen surely and accepted for 10
// frames without its elbow, then unsure (0.2), still where it was (well within the speed
// bound), is unconfirmed; with its elbow back, holding it at its forearm length, it passes.
TEST(Plausibility, AnUnsureHandItsElbowDoesNotHoldIsUnconfirmedEvenOnItsOwnTrack) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  double time = learn(gate, rig, params.learn_samples, counts);
  const auto p = personInCamera();
  const auto hand = [&](double confidence, bool elbow_seen) {
    Frame f = frameOf(rig, p, time += kDt);
    if (!elbow_seen) f.raw.points[I(Keypoint::kLeftElbow)].valid = false;
    f.kp.points[I(Keypoint::kLeftHand)].confidence = confidence;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
    return f.raw.points[I(Keypoint::kLeftHand)].valid;
  };
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(hand(0.9, false)) << i;  // sure: its track
  EXPECT_EQ(counts.total(), 0);
  EXPECT_FALSE(hand(0.2, false));
  EXPECT_EQ(counts.of(st::Implausible::kUnconfirmed), 1);
  EXPECT_TRUE(hand(0.2, true));
  EXPECT_EQ(counts.total(), 1);
}

// With the robot's arm in front of both eyes the detector finds a "person" in the room's
// wallpaper: a whole skeleton of plausible size 3.4 m away, whose parts agree with each other.
// Where the person was last accepted (1.5 m) bounds where the body can be:
// |Δz| ≤ body_speed_mps · Δt + body_margin_m (a limb: no farther behind than background_m
// more). 0.6 s later the speed references have expired (reacquire_s 0.5 s), the bound is
// 1.6 · 0.6 + 0.3 = 1.26 m < 1.9 m: every part goes as body_jump. 1.2 s later (2.22 m) the
// person may have walked there, and passes.
TEST(Plausibility, AWholeBodyWhereThePersonCannotHaveGotToIsDropped) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double time = learn(gate, rig, params.learn_samples, counts);
  ASSERT_EQ(counts.total(), 0);
  const double last = time - kDt;  // the last frame accepted
  const auto far = personInCamera(3.4);
  const double dz = 3.4 - 1.5;
  const double gap = 0.6;
  ASSERT_GT(gap, params.reacquire_s);
  ASSERT_GT(dz, params.body_speed_mps * gap + params.body_margin_m);
  Frame f = frameOf(rig, far, last + gap);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  const int jump = static_cast<int>(st::Implausible::kBodyJump);
  for (int k = 0; k < I(Keypoint::kLeftKnee); ++k) {
    EXPECT_FALSE(f.raw.points[k].valid) << k;
    EXPECT_EQ(counts.dropped[jump][k], 1) << k;
  }
  EXPECT_EQ(counts.total(), counts.of(st::Implausible::kBodyJump));

  // Its arms alone (no trunk point measured): still farther than the body can be.
  Frame arms = frameOf(rig, far, last + gap + kDt);
  for (Keypoint k : {Keypoint::kHead, Keypoint::kLeftShoulder, Keypoint::kRightShoulder,
                     Keypoint::kLeftHip, Keypoint::kRightHip})
    arms.raw.points[I(k)].valid = false;
  gate.apply(arms.kp, rig.rect, rig.disparity, arms.raw, counts);
  for (Keypoint k : {Keypoint::kLeftHand, Keypoint::kRightHand, Keypoint::kLeftElbow})
    EXPECT_FALSE(arms.raw.points[I(k)].valid) << I(k);

  const double later = 1.2;
  ASSERT_LT(dz, params.body_speed_mps * later + params.body_margin_m);
  st::PlausibilityCounts after;
  Frame g = frameOf(rig, far, last + later);
  gate.apply(g.kp, rig.rect, rig.disparity, g.raw, after);
  EXPECT_EQ(after.of(st::Implausible::kBodyJump), 0);
  EXPECT_TRUE(g.raw.points[I(Keypoint::kLeftShoulder)].valid);
  EXPECT_TRUE(g.raw.points[I(Keypoint::kHead)].valid);
}

// The whole body 0.6 m farther in one frame (the head, 5 cm in front, 0.55 m behind where
// the body was): its trunk points are body_jump while body_speed_mps · Δt + body_margin_m
// stays under 0.55 m (1.6 · 4/30 + 0.3 = 0.513 m), and every keypoint is dropped; 0.25 s
// later (1.6 · 0.25 + 0.3 = 0.70 m; the speed bound 2.5 · 0.25 + 0.06 = 0.685 m) all pass.
TEST(Plausibility, ABodyFartherThanItCanHaveGotIsHeldOffUntilItCouldHave) {
  Rig rig;
  st::PlausibilityParams params;
  st::PlausibilityGate gate(params);
  st::PlausibilityCounts counts;
  const double last = learn(gate, rig, 3, counts) - kDt;
  auto p = personInCamera();
  for (auto& q : p) q.z() += 0.6;
  const int jump = static_cast<int>(st::Implausible::kBodyJump);
  for (int i = 1; i <= 4; ++i) {
    st::PlausibilityCounts frame;
    Frame f = frameOf(rig, p, last + i * kDt);
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, frame);
    for (Keypoint k : {Keypoint::kHead, Keypoint::kLeftShoulder, Keypoint::kRightShoulder,
                       Keypoint::kLeftHip, Keypoint::kRightHip})
      EXPECT_EQ(frame.dropped[jump][I(k)], 1) << i << " " << I(k);
    EXPECT_EQ(frame.of(st::Implausible::kBodyJump), 5) << i;
    EXPECT_EQ(frame.total(), 9) << i;  // the arms: speed
  }
  st::PlausibilityCounts after;
  Frame f = frameOf(rig, p, last + 0.25);
  gate.apply(f.kp, rig.rect, rig.disparity, f.raw, after);
  EXPECT_EQ(after.total(), 0);
  EXPECT_EQ(onlyDropped(f.raw), -1);
}

namespace {

// A gate that has learned the person with its left arm's elbow and both hands unseen: a
// left hand measured now has no track and nothing anchors it (no elbow holds it).
double learnWithoutHands(st::PlausibilityGate& gate, const Rig& rig, int n,
                         st::PlausibilityCounts& counts) {
  for (int i = 0; i < n; ++i) {
    Frame f = frameOf(rig, personInCamera(), i * kDt);
    for (Keypoint k : {Keypoint::kLeftElbow, Keypoint::kLeftHand, Keypoint::kRightHand})
      f.raw.points[I(k)].valid = false;
    gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
  }
  return n * kDt;
}

// This frame: the person with its left hand at p_C (left elbow and right hand unseen).
Frame leftHandAt(const Rig& rig, const Eigen::Vector3d& p_C, double time) {
  auto p = personInCamera();
  p[I(Keypoint::kLeftHand)] = p_C;
  Frame f = frameOf(rig, p, time);
  f.raw.points[I(Keypoint::kLeftElbow)].valid = f.raw.points[I(Keypoint::kRightHand)].valid = false;
  return f;
}

}  // namespace

// A left hand first seen, nothing anchoring it: dropped as new_track on that frame; the next
// frame measures it 3 cm on, within reach (2.5 · 1/30 + 0.06 = 0.143 m): it passes. A guess
// that jumps 0.30 m between two frames starts no track until a frame sees it where the one
// before did; nor does one seen again after a frame without it.
TEST(Plausibility, ALoneFirstSightingStartsATrackOnlyWhenTheNextFrameSeesItThere) {
  Rig rig;
  st::PlausibilityParams params;
  const int fresh = static_cast<int>(st::Implausible::kNewTrack);
  const int hand = I(Keypoint::kLeftHand);
  const Eigen::Vector3d p = personInCamera()[hand];
  {
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double t0 = learnWithoutHands(gate, rig, params.learn_samples, counts);
    ASSERT_EQ(counts.total(), 0);
    Frame a = leftHandAt(rig, p, t0);
    gate.apply(a.kp, rig.rect, rig.disparity, a.raw, counts);
    EXPECT_FALSE(a.raw.points[hand].valid);
    EXPECT_EQ(counts.dropped[fresh][hand], 1);
    EXPECT_EQ(counts.total(), 1);
    Frame b = leftHandAt(rig, p + Eigen::Vector3d(0.03, 0.0, 0.0), t0 + kDt);
    gate.apply(b.kp, rig.rect, rig.disparity, b.raw, counts);
    EXPECT_TRUE(b.raw.points[hand].valid);
    EXPECT_EQ(counts.total(), 1);
  }
  {
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double t0 = learnWithoutHands(gate, rig, params.learn_samples, counts);
    const Eigen::Vector3d jumped = p + Eigen::Vector3d(0.0, -0.30, 0.0);
    ASSERT_GT(0.30, params.max_speed_mps * kDt + params.speed_margin_m);
    const std::array<std::pair<Eigen::Vector3d, bool>, 4> frames = {{
        {p, false},       // first sighting
        {jumped, false},  // 0.30 m from it: another guess
        {jumped, true},   // where the last frame saw it: a track
        {jumped, true},
    }};
    for (int i = 0; i < 4; ++i) {
      Frame f = leftHandAt(rig, frames[i].first, t0 + i * kDt);
      gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
      EXPECT_EQ(f.raw.points[hand].valid, frames[i].second) << i;
    }
    EXPECT_EQ(counts.dropped[fresh][hand], 2);
    EXPECT_EQ(counts.total(), 2);
  }
  {
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double t0 = learnWithoutHands(gate, rig, params.learn_samples, counts);
    for (int i = 0; i < 4; ++i) {  // frame 1 does not measure the hand
      Frame f = leftHandAt(rig, p, t0 + i * kDt);
      if (i == 1) f.raw.points[hand].valid = false;
      gate.apply(f.kp, rig.rect, rig.disparity, f.raw, counts);
      if (i != 1) {
        EXPECT_EQ(f.raw.points[hand].valid, i == 3) << i;
      }
    }
    EXPECT_EQ(counts.dropped[fresh][hand], 2);
  }
  {  // off: the first sighting passes
    params.new_track_confirm = false;
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double t0 = learnWithoutHands(gate, rig, params.learn_samples, counts);
    Frame a = leftHandAt(rig, p, t0);
    gate.apply(a.kp, rig.rect, rig.disparity, a.raw, counts);
    EXPECT_TRUE(a.raw.points[hand].valid);
    EXPECT_EQ(counts.total(), 0);
  }
}

// Near the robot a first sighting starts its track at once: the same lone left hand with the
// robot's body (a 5 cm sphere) 0.20 m from it — 0.15 m from its surface, inside
// new_track_near_m (0.3 m), outside self_margin_m (0.08 m) — passes on its first frame; with
// the sphere 0.55 m away (0.50 m from its surface) it is new_track.
TEST(Plausibility, AFirstSightingNearTheRobotStartsItsTrackAtOnce) {
  Rig rig;
  st::PlausibilityParams params;
  const int hand = I(Keypoint::kLeftHand);
  const Eigen::Vector3d p_R = rig.X_RCl * personInCamera()[hand];
  ppsbed::core::kinematics::RobotModel robot;
  robot.links.resize(1);
  ppsbed::core::kinematics::Geometry ball;
  ball.type = ppsbed::core::kinematics::GeometryType::kSphere;
  ball.size = {0.05, 0.05, 0.05};
  robot.links[0].collisions = {ball};
  for (const auto& [offset, passes] : {std::pair{0.20, true}, std::pair{0.55, false}}) {
    st::SelfModel self(robot);
    const std::vector<Eigen::Isometry3d> X_RL = {
        Eigen::Isometry3d(Eigen::Translation3d(p_R + Eigen::Vector3d(offset, 0.0, 0.0)))};
    self.setPose(X_RL);
    ASSERT_NEAR(self.distance(p_R), offset - 0.05, 1e-12);
    st::PlausibilityGate gate(params);
    st::PlausibilityCounts counts;
    const double t0 = learnWithoutHands(gate, rig, params.learn_samples, counts);
    Frame a = leftHandAt(rig, personInCamera()[hand], t0);
    gate.apply(a.kp, rig.rect, rig.disparity, a.raw, counts, &self);
    EXPECT_EQ(a.raw.points[hand].valid, passes) << offset;
    EXPECT_EQ(counts.of(st::Implausible::kNewTrack), passes ? 0 : 1) << offset;
  }
}
