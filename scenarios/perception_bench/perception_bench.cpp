#include "scenarios/perception_bench/perception_bench.hpp"

#include <fmt/format.h>

#include <time.h>

#include <chrono>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/anatomical_truth.hpp"
#include "sim/render/camera.hpp"
#include "sim/render/ground_truth.hpp"

namespace ppsbed::scenarios::bench {
namespace {

namespace render = sim::render;
using core::kNumKeypoints;

// Wall-clock and process CPU time of a block, added to two counters.
class StageClock {
 public:
  StageClock(double& wall_s, double& cpu_s)
      : wall_(wall_s), cpu_(cpu_s), t0_(std::chrono::steady_clock::now()), c0_(cpuNow()) {}
  ~StageClock() {
    wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    cpu_ += cpuNow() - c0_;
  }

 private:
  static double cpuNow() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
  double& wall_;
  double& cpu_;
  std::chrono::steady_clock::time_point t0_;
  double c0_;
};

// The truth in R, its projection into the left image and each point's range.
struct FrameTruth {
  std::array<Eigen::Vector3d, kNumKeypoints> p_R{};
  std::array<Eigen::Vector3d, 2> hand_centre_R{}, hand_tip_R{};
  std::vector<render::ProjectedPoint> left;
  std::array<Eigen::Vector2d, 2> hand_centre_uv{};
};

FrameTruth truthOf(const BenchSetup& b, const sim::human::Mannequin& body,
                   const render::StereoRender& frame) {
  const AnatomicalTruth t = anatomicalTruth(body.skeleton(), body.state());
  const Eigen::Isometry3d X_RW = b.scenario.X_WR.inverse();
  FrameTruth f;
  const auto scored = t.scored(b.keypoints.hand_point);
  for (int k = 0; k < kNumKeypoints; ++k) f.p_R[k] = X_RW * scored[k];
  for (int s = 0; s < 2; ++s) {
    f.hand_centre_R[s] = X_RW * t.hand_centre_W[s];
    f.hand_tip_R[s] = X_RW * t.hand_tip_W[s];
  }
  f.left = render::projectPoints(f.p_R, b.X_RCl, b.render.intrinsics, frame.frame.depth_left);
  for (int s = 0; s < 2; ++s)
    f.hand_centre_uv[s] =
        render::projectPixel(b.render.intrinsics, b.X_RCl.inverse() * f.hand_centre_R[s]);
  return f;
}

void score(const BenchSetup& b, const FrameTruth& truth, const core::Keypoints2D& kp2d,
           const core::Skeleton3D& passed, FrameRecord& rec) {
  for (int k = 0; k < kNumKeypoints; ++k) {
    KeypointSample& s = rec.keypoints[k];
    s.range_m = (truth.p_R[k] - b.X_RCl.translation()).norm();
    s.visible = truth.left[k].visible;
    const core::Keypoint3D& p = passed.points[k];
    const bool has_p = p.valid && p.p_R.allFinite();
    if (!s.visible) {  // what the PPS got for a part the network could not see
      if (has_p) s.hidden_error3d_m = (p.p_R - truth.p_R[k]).norm();
      continue;
    }
    if (kp2d.points[k].valid) s.error2d_px = (kp2d.points[k].uv_px - truth.left[k].uv_px).norm();
    if (!has_p) continue;
    s.error3d_m = (p.p_R - truth.p_R[k]).norm();
    s.depth_error_m = (b.X_RCl.linear().col(2)).dot(p.p_R - truth.p_R[k]);
    const int side = k == static_cast<int>(core::Keypoint::kLeftHand)    ? 0
                     : k == static_cast<int>(core::Keypoint::kRightHand) ? 1
                                                                         : -1;
    if (side < 0) continue;
    s.to_centre_m = (p.p_R - truth.hand_centre_R[side]).norm();
    s.to_tip_m = (p.p_R - truth.hand_tip_R[side]).norm();
  }
}

// PPSBED_BENCH_DEBUG_DIR=DIR: every frame's left image with the 2D keypoints (green) and
// the projected truth (blue crosses), for looking at what the network did.
void debugImage(const FrameRecord& rec, const cv::Mat& left, const FrameTruth& truth,
                const core::keypoints::KeypointsOutput& out) {
  const core::Keypoints2D& kp = out.keypoints;
  static const char* dir = std::getenv("PPSBED_BENCH_DEBUG_DIR");
  if (!dir || !*dir) return;
  cv::Mat img = left.clone();
  for (int k = 0; k < kNumKeypoints; ++k) {
    // hands red / yellow, elbows magenta / cyan, the rest green / blue (estimate / truth)
    const bool hand = k == 5 || k == 6, elbow = k == 3 || k == 4;
    const cv::Scalar est = hand    ? cv::Scalar(0, 0, 255)
                           : elbow ? cv::Scalar(255, 0, 255)
                                   : cv::Scalar(0, 255, 0);
    const cv::Scalar tru = hand    ? cv::Scalar(0, 255, 255)
                           : elbow ? cv::Scalar(255, 255, 0)
                                   : cv::Scalar(255, 0, 0);
    if (truth.left[k].in_image)
      cv::drawMarker(img, cv::Point2d(truth.left[k].uv_px.x(), truth.left[k].uv_px.y()), tru,
                     cv::MARKER_CROSS, 7, 1);
    if (kp.points[k].valid)
      cv::circle(img, cv::Point2d(kp.points[k].uv_px.x(), kp.points[k].uv_px.y()), 2, est, -1);
  }
  if (out.landmarks)
    for (int l : {17, 19, 21}) {  // the left hand's pinky, index, thumb (white)
      const auto& p = (*out.landmarks)[l].uv_px;
      cv::circle(img, cv::Point2d(p.x(), p.y()), 1, cv::Scalar(255, 255, 255), -1);
    }
  for (const Eigen::Vector2d& c : truth.hand_centre_uv)  // the hands' centres (orange)
    cv::drawMarker(img, cv::Point2d(c.x(), c.y()), cv::Scalar(0, 128, 255), cv::MARKER_TILTED_CROSS,
                   7, 1);
  cv::imwrite(fmt::format("{}/a{}_f{:03d}.png", dir, rec.approach, rec.frame), img);
}

}  // namespace

BenchResult runPerceptionBench(const BenchSetup& b, const std::function<void(int, int)>& progress) {
  sim::human::Mannequin body = *b.body;
  render::StereoRenderer renderer(b.render, b.room, &b.robot);
  auto estimator = core::keypoints::makeKeypointsEstimator(b.keypoints);
  core::stereo::StereoPipeline stereo(b.stereo);
  stereo.setSelfModel(core::stereo::SelfModel(b.robot));
  stereo.setRobotLinks(b.X_RL);
  const double r_min = b.ranges.front(), r_max = b.ranges.back();
  const int per_approach = scheduledFrames(b.schedule, r_min, r_max);
  const int total = per_approach * static_cast<int>(b.approaches.size());
  BenchResult result;
  result.frames.reserve(total);
  render::StereoRender out;
  sim::human::HumanPose pose;
  core::Skeleton3D skeleton;
  core::Obstacles obstacles;
  const Eigen::Isometry3d X_WCl = b.X_WCl();
  for (std::size_t a = 0; a < b.approaches.size(); ++a) {
    estimator->reset();
    stereo.reset();
    for (int i = 0; i < per_approach; ++i) {
      FrameRecord rec;
      rec.approach = static_cast<int>(a);
      rec.frame = i;
      rec.t = i * b.schedule.frame_dt;
      rec.part_range_m = scheduledRange(b.schedule, r_min, r_max, i);
      poseAtRange(b.approaches[a], body.skeleton(), X_WCl, rec.part_range_m, b.keypoints.hand_point,
                  pose);
      body.setPose(pose);
      {
        StageClock clock(rec.render_s, rec.render_cpu_s);
        const render::HumanMeshView view = render::humanMeshView(body.mesh());
        render::SceneState scene;
        scene.t = rec.t;
        scene.X_WR = b.scenario.X_WR;
        scene.X_RL = b.X_RL;
        scene.human = &view;
        scene.X_RCl = b.X_RCl;
        scene.X_RCr = b.X_RCr;
        renderer.render(scene, out);
      }
      const FrameTruth truth = truthOf(b, body, out);
      core::keypoints::KeypointsInput in;
      in.t = rec.t;
      in.left_bgr = out.frame.left;
      core::keypoints::TrueKeypoints2D tk;
      for (int k = 0; k < kNumKeypoints; ++k)
        tk.points[k] = {truth.left[k].uv_px, truth.left[k].visible};
      in.truth = tk;
      core::keypoints::KeypointsOutput kp;
      {
        StageClock clock(rec.keypoints_s, rec.keypoints_cpu_s);
        kp = estimator->estimate(in);
      }
      core::StereoFrame frame = out.frame;
      frame.depth_left = cv::Mat();  // perception sees only the colour images
      frame.labels_left = cv::Mat();
      {
        StageClock clock(rec.stereo_s, rec.stereo_cpu_s);
        const auto report = stereo.process(frame, kp.keypoints, skeleton, obstacles);
        rec.rejected = report.plausibility;
        for (int k = 0; k < kNumKeypoints; ++k) {
          rec.keypoints[k].status = report.keypoint_status[k];
          for (int r = 0; r < core::stereo::kNumImplausible; ++r)
            if (report.plausibility.dropped[r][k] > 0) rec.keypoints[k].dropped = r;
        }
      }
      score(b, truth, kp.keypoints, skeleton, rec);
      debugImage(rec, out.frame.left, truth, kp);
      result.frames.push_back(rec);
      if (progress) progress(static_cast<int>(result.frames.size()), total);
    }
  }
  return result;
}

}  // namespace ppsbed::scenarios::bench
