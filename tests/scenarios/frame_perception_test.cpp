// FramePerception: a camera frame's keypoints and disparity on two worker threads give the
// bytes of the stages called one after the other on the calling thread, frame after frame;
// the 3D skeleton lands on the surface the analytic scene puts under each keypoint.
#include "scenarios/frame_perception.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

#include "tests/core/perception/stereo/scene_fixtures.hpp"

namespace ppsbed::scenarios {
namespace {
namespace t = ppsbed::test;
using core::Keypoint;
constexpr int I(Keypoint k) { return static_cast<int>(k); }

// Three wall patches (boxes) in front of a wall; the "keypoints" are the projections of the
// points P_k at the middle of their front faces.
struct Scene {
  t::Scene scene;
  std::array<Eigen::Vector3d, 3> P;
  std::array<Keypoint, 3> parts{Keypoint::kHead, Keypoint::kLeftHand, Keypoint::kRightHand};
  explicit Scene(double shift) {
    scene.planes.push_back(t::wallAt(2.5));
    const double z[3] = {1.0 + shift, 0.8 - shift, 0.9};
    const double y[3] = {0.0, 0.22, -0.25};
    const double up[3] = {0.45, 0.1, 0.12};
    for (int i = 0; i < 3; ++i) {
      scene.boxes.push_back(t::boxAt(z[i], {0.05, 0.07, 0.07}, y[i], up[i]));
      P[i] = t::inFront(z[i], y[i], up[i]);
    }
  }
};

// A keypoint stage that reports the true projections, with the thread it ran on.
class ProjectingEstimator : public core::keypoints::Keypoints2DEstimator {
 public:
  std::vector<std::array<Eigen::Vector3d, 3>> points;  // per frame index
  std::vector<core::Keypoints2D> seen;
  std::thread::id thread;
  bool fail = false;
  core::keypoints::KeypointsOutput estimate(const core::keypoints::KeypointsInput& in) override {
    if (fail) throw std::runtime_error("network failed");
    thread = std::this_thread::get_id();
    core::keypoints::KeypointsOutput out;
    out.keypoints.t = in.t;
    out.status = core::keypoints::KeypointsStatus::kOk;
    const auto& P = points[static_cast<std::size_t>(std::lround(in.t / 0.033))];
    const Scene s(0.0);
    for (int i = 0; i < 3; ++i)
      out.keypoints.points[I(s.parts[i])] = {t::project(k, X_RCl, P[i]), 0.9, true};
    seen.push_back(out.keypoints);
    return out;
  }
  void reset() override {}
  const char* backendName() const override { return "projecting"; }
  core::CameraIntrinsics k;
  Eigen::Isometry3d X_RCl;
};

struct Frames {
  std::vector<core::StereoFrame> frames;
  std::vector<std::array<Eigen::Vector3d, 3>> points;
  Eigen::Isometry3d X_RCl, X_RCr;
  Frames() {
    t::icubEyePoses(0.0, 2 * std::atan(0.034 / 1.0), 0.0, X_RCl, X_RCr);
    for (int f = 0; f < 4; ++f) {
      const Scene s(0.02 * f);  // the patches move between frames
      frames.push_back(
          t::renderStereo(s.scene, core::CameraIntrinsics{}, X_RCl, X_RCr, 1, f * 0.033));
      points.push_back(s.P);
    }
  }
};

FrameJob jobOf(const core::StereoFrame& f) {
  FrameJob job;
  job.frame = f;
  job.keypoints.t = f.t;
  job.keypoints.left_bgr = job.frame.left;
  return job;
}

// The scene's truths are the surfaces under the keypoints: measured as they are.
core::stereo::StereoParams surfaceParams() {
  core::stereo::StereoParams p;
  p.skeleton.surface_to_centre = false;
  // Three lone keypoints nothing anchors: each would start its track a frame late
  // (new_track), and the first frame's skeleton is what the surface test reads.
  p.plausibility.new_track_confirm = false;
  return p;
}

std::vector<FrameResult> runAll(const Frames& fr, bool parallel, std::thread::id* net_thread) {
  ProjectingEstimator est;
  est.points = fr.points;
  est.X_RCl = fr.X_RCl;
  core::stereo::StereoPipeline stereo{surfaceParams()};
  FramePerception perception(est, stereo, parallel);
  std::vector<FrameResult> out;
  for (const auto& f : fr.frames) {
    perception.submit(jobOf(f));
    EXPECT_TRUE(perception.pending());
    EXPECT_EQ(perception.pendingTime(), f.t);
    out.push_back(perception.collect());
    EXPECT_FALSE(perception.pending());
  }
  if (net_thread) *net_thread = est.thread;
  return out;
}

void expectSameSkeleton(const core::Skeleton3D& a, const core::Skeleton3D& b) {
  EXPECT_EQ(a.t, b.t);
  for (int k = 0; k < core::kNumKeypoints; ++k) {
    EXPECT_EQ(a.points[k].valid, b.points[k].valid) << k;
    EXPECT_EQ(a.points[k].p_R, b.points[k].p_R) << k;  // bit for bit
  }
}

TEST(FramePerception, ParallelGivesTheBytesOfTheStagesCalledInline) {
  const Frames fr;
  std::thread::id net;
  const auto parallel = runAll(fr, true, &net);
  EXPECT_NE(net, std::this_thread::get_id());
  const auto serial = runAll(fr, false, &net);
  EXPECT_EQ(net, std::this_thread::get_id());
  // The reference: the two stages called directly, frame after frame.
  ProjectingEstimator est;
  est.points = fr.points;
  est.X_RCl = fr.X_RCl;
  core::stereo::StereoPipeline stereo{surfaceParams()};
  ASSERT_EQ(parallel.size(), fr.frames.size());
  for (std::size_t f = 0; f < fr.frames.size(); ++f) {
    const auto job = jobOf(fr.frames[f]);
    const auto kp = est.estimate(job.keypoints);
    core::Skeleton3D sk;
    core::Obstacles obs;
    const auto report = stereo.process(job.frame, kp.keypoints, sk, obs);
    for (const auto* r : {&parallel[f], &serial[f]}) {
      EXPECT_EQ(r->t, fr.frames[f].t);
      EXPECT_EQ(r->report.status, report.status);
      expectSameSkeleton(r->skeleton, sk);
      ASSERT_EQ(r->obstacles.items.size(), obs.items.size());
      for (std::size_t i = 0; i < obs.items.size(); ++i)
        EXPECT_EQ(r->obstacles.items[i].p_R, obs.items[i].p_R);
      EXPECT_GE(r->keypoints_s, 0.0);
      EXPECT_GT(r->stereo_s, 0.0);
    }
  }
}

TEST(FramePerception, TheSkeletonLandsOnTheSurfaceUnderEachKeypoint) {
  const Frames fr;
  const auto results = runAll(fr, true, nullptr);
  // The median filter (window 9) passes the first frames' values through only once it has
  // them; the first frame's skeleton is its own measurement.
  const FrameResult& r = results.front();
  ASSERT_EQ(r.report.status, core::stereo::FrameStatus::kOk);
  const Scene s(0.0);
  for (int i = 0; i < 3; ++i) {
    const auto& p = r.skeleton.points[I(s.parts[i])];
    ASSERT_TRUE(p.valid) << i;
    EXPECT_LT((p.p_R - fr.points[0][i]).norm(), 0.02) << i << ": " << p.p_R.transpose();
  }
  EXPECT_FALSE(r.skeleton.points[I(Keypoint::kLeftElbow)].valid);
}

TEST(FramePerception, MisuseAndStageErrorsAreReported) {
  const Frames fr;
  for (bool parallel : {true, false}) {
    ProjectingEstimator est;
    est.points = fr.points;
    est.X_RCl = fr.X_RCl;
    core::stereo::StereoPipeline stereo{core::stereo::StereoParams{}};
    FramePerception p(est, stereo, parallel);
    EXPECT_THROW(p.collect(), std::logic_error);
    p.submit(jobOf(fr.frames[0]));
    EXPECT_THROW(p.submit(jobOf(fr.frames[1])), std::logic_error);
    p.collect();
    est.fail = true;
    if (parallel) {
      p.submit(jobOf(fr.frames[1]));
      EXPECT_THROW(p.collect(), std::runtime_error);
    } else {
      EXPECT_THROW(p.submit(jobOf(fr.frames[1])), std::runtime_error);
    }
  }
}

}  // namespace
}  // namespace ppsbed::scenarios
