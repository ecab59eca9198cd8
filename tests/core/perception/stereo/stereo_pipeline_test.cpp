// The whole stereo stage on an analytically rendered stand-in of a person (spheres for the
// head and hands, boxes for the torso and arms) in front of a wall: rectify → SGBM →
// skeleton3D → obstacles, with statuses for frames without keypoints or with bad eye poses.
#include "core/perception/stereo/stereo_pipeline.hpp"

#include <gtest/gtest.h>

#include "core/perception/stereo/true_disparity.hpp"
#include "scene_fixtures.hpp"

namespace st = ppsbed::core::stereo;
namespace t = ppsbed::test;
using ppsbed::core::CameraIntrinsics;
using ppsbed::core::Keypoint;
using ppsbed::core::Keypoints2D;
using ppsbed::core::Obstacles;
using ppsbed::core::Skeleton3D;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr int I(Keypoint k) { return static_cast<int>(k); }

struct Person {
  t::Scene scene;
  // Sphere centres of the head and hands (root frame).
  Eigen::Vector3d head, l_hand, r_hand;
  Person(double distance) {
    scene.planes.push_back(t::wallAt(2.5));
    head = t::inFront(distance, 0.0, 0.45);
    l_hand = t::inFront(distance - 0.15, 0.25, 0.05);  // person's left = robot's right
    r_hand = t::inFront(distance - 0.10, -0.28, 0.10);
    scene.spheres.push_back({head, 0.09});
    scene.spheres.push_back({l_hand, 0.045});
    scene.spheres.push_back({r_hand, 0.045});
    scene.boxes.push_back(t::boxAt(distance + 0.05, {0.1, 0.18, 0.25}, 0.0, 0.1));
  }
};

// True 2D keypoints (projected centres) and the surface point each one's pixel sees.
void trueInputs(const Person& p, const ppsbed::core::StereoFrame& f, Keypoints2D& kp,
                std::array<Eigen::Vector3d, 3>& surface) {
  const Eigen::Vector3d centres[3] = {p.head, p.l_hand, p.r_hand};
  const Keypoint parts[3] = {Keypoint::kHead, Keypoint::kLeftHand, Keypoint::kRightHand};
  kp = Keypoints2D{};
  kp.t = f.t;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d uv = t::project(f.intrinsics, f.X_RCl, centres[i]);
    kp.points[I(parts[i])] = {uv, 0.9, true};
    const Eigen::Vector3d d = t::pixelRay(f.intrinsics, f.X_RCl, uv.x(), uv.y());
    surface[i] = f.X_RCl.translation() + t::castRay(p.scene, f.X_RCl.translation(), d).distance * d;
  }
}
// The person at 1 m before eyes verged by 4°, with its true 2D keypoints.
struct PersonView {
  ppsbed::core::StereoFrame frame;
  Keypoints2D kp;
};
// The person's three keypoints are not a body the plausibility stage can anchor, so each
// starts no track on its first frame (new_track, plausibility_test.cpp): for the tests that
// read a fresh pipeline's first frame, that check is off.
st::StereoParams firstFrameParams() {
  st::StereoParams p;
  p.plausibility.new_track_confirm = false;
  return p;
}

PersonView personAtOneMetre() {
  const Person person(1.0);
  Eigen::Isometry3d X_RCl, X_RCr;
  t::icubEyePoses(0.0, 4 * kDeg, 0.0, X_RCl, X_RCr);
  PersonView v{t::renderStereo(person.scene, CameraIntrinsics{}, X_RCl, X_RCr), {}};
  std::array<Eigen::Vector3d, 3> surface;
  trueInputs(person, v.frame, v.kp, surface);
  return v;
}
}  // namespace

TEST(StereoPipeline, HeadAndHandsAtOneMetreWithinTwoCentimetres) {
  const Person person(1.0);
  Eigen::Isometry3d X_RCl, X_RCr;
  t::icubEyePoses(0.0, 2 * std::atan(0.034 / 1.0), 0.0, X_RCl, X_RCr);  // fixating at 1 m
  ppsbed::core::StereoFrame frame = t::renderStereo(person.scene, CameraIntrinsics{}, X_RCl, X_RCr);
  Keypoints2D kp;
  std::array<Eigen::Vector3d, 3> surface;
  trueInputs(person, frame, kp, surface);

  st::StereoParams params;
  params.skeleton.valence[I(Keypoint::kHead)] = 1.0;
  params.skeleton.valence[I(Keypoint::kLeftHand)] = -0.5;
  params.skeleton.surface_to_centre = false;  // scored against the surfaces
  st::StereoPipeline pipe(params);
  Skeleton3D skel;
  Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  for (int i = 0; i < 5; ++i) {
    frame.t = kp.t = i / 30.0;
    const st::FrameReport r = pipe.process(frame, kp, skel, obs);
    ASSERT_EQ(r.status, st::FrameStatus::kOk);
    EXPECT_EQ(r.rectification_recomputed, i == 0);
    EXPECT_EQ(r.measure.measured, 3);
  }
  const Keypoint parts[3] = {Keypoint::kHead, Keypoint::kLeftHand, Keypoint::kRightHand};
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(skel.points[I(parts[i])].valid);
    const double err = (skel.points[I(parts[i])].p_R - surface[i]).norm();
    std::printf("%s: 3D error %.4f m\n", ppsbed::core::keypointName(parts[i]).data(), err);
    EXPECT_LT(err, 0.02);
  }
  ASSERT_EQ(obs.items.size(), 3u);
  EXPECT_EQ(obs.items[0].part, Keypoint::kHead);
  EXPECT_EQ(obs.items[0].valence, 1.0);
  EXPECT_EQ(obs.items[1].valence, -0.5);
  EXPECT_EQ(obs.items[2].valence, 0.0);
  EXPECT_EQ(obs.items[0].radius, 0.035);

  // Quality of the disparity on the person's pixels (labels: wall 1, torso box 2, spheres 3–5).
  cv::Mat truth, labels;
  st::trueDisparityFromDepth(pipe.rectifier(), frame.depth_left, truth);
  pipe.rectifier().remapLeft(frame.labels_left, labels, true);
  const cv::Mat person_mask = labels >= 2;
  const auto q = st::evaluateDisparity(pipe.disparity(), truth, person_mask);
  std::printf("person pixels %d: EPE %.3f px, bad1 %.4f, bad3 %.4f, invalid %.4f\n", q.pixels,
              q.epe_px, q.bad1_rate, q.bad3_rate, q.invalid_rate);
  EXPECT_LT(q.epe_px, 0.5);
  EXPECT_LT(q.bad3_rate, 0.1);
}

TEST(StereoPipeline, EyesMoveBetweenFramesRectificationFollows) {
  const Person person(0.8);
  st::StereoPipeline pipe(firstFrameParams());
  Skeleton3D skel;
  Obstacles obs;
  int frame_index = 0;
  for (double vergence_deg : {4.0, 12.0}) {
    Eigen::Isometry3d X_RCl, X_RCr;
    t::icubEyePoses(-6 * kDeg, vergence_deg * kDeg, 0.0, X_RCl, X_RCr);
    ppsbed::core::StereoFrame frame =
        t::renderStereo(person.scene, CameraIntrinsics{}, X_RCl, X_RCr, 2, 0.1 * frame_index);
    Keypoints2D kp;
    std::array<Eigen::Vector3d, 3> surface;
    trueInputs(person, frame, kp, surface);
    pipe.reset();  // fresh filter: compare this pose's measurement alone
    const st::FrameReport r = pipe.process(frame, kp, skel, obs);
    ASSERT_EQ(r.status, st::FrameStatus::kOk);
    EXPECT_TRUE(r.rectification_recomputed);
    EXPECT_LT((skel.points[I(Keypoint::kHead)].p_R - surface[0]).norm(), 0.02) << vergence_deg;
    ++frame_index;
  }
}

TEST(StereoPipeline, NoKeypointsThenHoldThenDrop) {
  auto [frame, kp] = personAtOneMetre();
  st::StereoPipeline pipe(firstFrameParams());
  Skeleton3D skel;
  Obstacles obs;
  ASSERT_EQ(pipe.process(frame, kp, skel, obs).status, st::FrameStatus::kOk);
  const Eigen::Vector3d head = skel.points[0].p_R;
  const Keypoints2D empty{};
  frame.t = 0.1;
  st::FrameReport r = pipe.process(frame, empty, skel, obs);
  EXPECT_EQ(r.status, st::FrameStatus::kNoKeypoints);
  EXPECT_EQ(r.keypoint_status[0], st::KeypointStatus::kHeld);
  EXPECT_EQ(skel.points[0].p_R, head);
  EXPECT_EQ(obs.items.size(), 3u);
  frame.t = 0.25;
  r = pipe.process(frame, empty, skel, obs);
  EXPECT_EQ(r.keypoint_status[0], st::KeypointStatus::kLost);
  EXPECT_TRUE(obs.items.empty());
  for (const auto& p : skel.points) {
    EXPECT_FALSE(p.valid);
    EXPECT_TRUE(p.p_R.allFinite());
  }
}

// The disparity of a frame is matched only around the last frame's keypoints: the region
// holds every keypoint (rectified) with the margin, the result on the keypoints is that of
// whole-image matching, and a frame without keypoints makes the next one whole again.
TEST(StereoPipeline, DisparityRegionFollowsTheLastKeypoints) {
  auto [frame, kp] = personAtOneMetre();
  st::StereoParams whole_params;
  whole_params.roi_margin_px = 0;
  st::StereoPipeline pipe(st::StereoParams{}), whole(whole_params);
  Skeleton3D skel, skel_whole;
  Obstacles obs;
  EXPECT_TRUE(pipe.nextRegion().empty());
  for (int f = 0; f < 3; ++f) {
    frame.t = f / 30.0;
    kp.t = frame.t;
    ASSERT_EQ(pipe.process(frame, kp, skel, obs).status, st::FrameStatus::kOk);
    ASSERT_EQ(whole.process(frame, kp, skel_whole, obs).status, st::FrameStatus::kOk);
    const cv::Rect region = pipe.nextRegion();
    ASSERT_FALSE(region.empty());
    EXPECT_LT(region.area(), frame.left.size().area());
    for (const auto& k : kp.points) {
      if (!k.valid) continue;
      const Eigen::Vector2d r = pipe.rectifier().rectifyLeftPixel(k.uv_px);
      const int m = st::StereoParams{}.roi_margin_px;
      const cv::Point c(static_cast<int>(r.x()), static_cast<int>(r.y()));
      const cv::Rect need =
          cv::Rect(c - cv::Point(m, m), c + cv::Point(m, m)) & cv::Rect({0, 0}, frame.left.size());
      EXPECT_EQ(need & region, need) << "keypoint at " << c << ", region " << region;
    }
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR((skel.points[i].p_R - skel_whole.points[i].p_R).norm(), 0.0, 2e-3) << i;
  }
  frame.t = 0.2;
  pipe.process(frame, Keypoints2D{}, skel, obs);
  EXPECT_TRUE(pipe.nextRegion().empty());
}

TEST(StereoPipeline, KeypointsOnNothingGiveNo3D) {
  t::Scene scene;
  scene.planes.push_back(t::wallAt(8.0));  // beyond max depth
  Eigen::Isometry3d X_RCl, X_RCr;
  t::icubEyePoses(0.0, 0.0, 0.0, X_RCl, X_RCr);
  ppsbed::core::StereoFrame frame = t::renderStereo(scene, CameraIntrinsics{}, X_RCl, X_RCr, 1);
  Keypoints2D kp;
  kp.points[0] = {Eigen::Vector2d(200, 120), 1.0, true};
  st::StereoPipeline pipe(st::StereoParams{});
  Skeleton3D skel;
  Obstacles obs;
  const st::FrameReport r = pipe.process(frame, kp, skel, obs);
  EXPECT_EQ(r.status, st::FrameStatus::kNo3D);
  EXPECT_STREQ(st::frameStatusName(r.status), "no 3D this frame");
  EXPECT_FALSE(skel.points[0].valid);
  EXPECT_TRUE(obs.items.empty());
}
