#pragma once
// The stereo stage of one camera frame: rectify (from the frame's eye poses) → disparity →
// skeleton3D → obstacles. Entry point for the runner.
//
//   StereoPipeline pipe(params);                       // SGBM unless a matcher is given
//   FrameReport r = pipe.process(frame, keypoints2d, skeleton, obstacles);
//
// or in two stages, so that the disparity (which needs no keypoints) can be computed beside
// the keypoint network:
//   pipe.prepare(frame);                               // rectify + disparity
//   FrameReport r = pipe.finish(keypoints2d, skeleton, obstacles);
//
// Bad input (images that do not match the intrinsics, invalid intrinsics) throws
// StereoInputError. Run-time trouble is a status, never NaN: with no usable 2D keypoint
// (kNoKeypoints) or degenerate eye poses (kDegenerateEyes) no disparity is computed and the
// skeleton filter only holds its last positions (for hold_time_s); kNo3D means keypoints came
// but none got a 3D position. Obstacles always come from the filtered skeleton.
#include <limits>
#include <memory>

#include "core/perception/stereo/disparity.hpp"
#include "core/perception/stereo/plausibility.hpp"
#include "core/perception/stereo/rectify.hpp"
#include "core/perception/stereo/skeleton3d.hpp"
#include "core/perception/stereo/stereo_frame.hpp"

namespace ppsbed::core::stereo {

struct StereoParams {
  RectifyParams rectify;
  SgbmParams sgbm;
  Skeleton3DParams skeleton;
  // The disparity is computed only around the last frame's keypoints (their box in the
  // rectified image grown by this many px plus half the sampling window): skeleton3D reads
  // it nowhere else. A keypoint that moved farther between two frames misses its 3D for one
  // frame (the filter holds it); without keypoints the next frame is matched whole.
  // 0 = always the whole image.
  int roi_margin_px = 32;
  // The plausibility stage on each frame's measurement, before the limb rules and the
  // filter (plausibility.hpp).
  PlausibilityParams plausibility;
};

enum class FrameStatus : int { kOk = 0, kNoKeypoints, kDegenerateEyes, kNo3D };
const char* frameStatusName(FrameStatus s);

struct FrameReport {
  FrameStatus status = FrameStatus::kOk;
  bool rectification_recomputed = false;
  MeasureInfo measure;  // this frame's raw measurement
  // For logs: skeleton3D's measurement before the plausibility stage (valid = measured) and
  // each measured keypoint's signed distance to the robot's own body (+inf otherwise).
  Skeleton3D measured;
  std::array<double, kNumKeypoints> self_m;
  int limbs_corrected = 0;
  PlausibilityCounts plausibility;  // keypoints the plausibility stage dropped this frame
  std::array<KeypointStatus, kNumKeypoints> keypoint_status{};
  FrameReport() { self_m.fill(std::numeric_limits<double>::infinity()); }
};

class StereoPipeline {
 public:
  explicit StereoPipeline(const StereoParams& params,
                          std::unique_ptr<DisparityMatcher> matcher = nullptr);

  // One frame. `skeleton` receives the filtered skeleton (t = frame.t), `obstacles` the
  // obstacles made from it.
  FrameReport process(const StereoFrame& frame, const Keypoints2D& keypoints, Skeleton3D& skeleton,
                      Obstacles& obstacles);

  // The same frame in two stages: prepare() checks the frame, rectifies it and (unless told
  // not to) computes its disparity; finish() makes the skeleton from it. finish() always
  // refers to the last prepared frame.
  void prepare(const StereoFrame& frame, bool compute_disparity = true);
  FrameReport finish(const Keypoints2D& keypoints, Skeleton3D& skeleton, Obstacles& obstacles);

  // Intermediate results of the last processed frame (for logs, figures, EPE).
  const Rectifier& rectifier() const { return rectifier_; }
  const cv::Mat& leftRect() const { return left_rect_; }
  const cv::Mat& rightRect() const { return right_rect_; }
  const cv::Mat& disparity() const { return disparity_; }  // CV_32FC1, px
  const Skeleton3D& rawSkeleton() const { return raw_; }   // after limbs, before the filter
  const StereoParams& params() const { return params_; }
  // The robot's own body (its collision primitives) and, before each finish(), its link
  // poses at the frame: keypoints on it are dropped (plausibility.hpp, `self`). Without a
  // model nothing is.
  void setSelfModel(SelfModel model) { self_ = std::move(model); }
  void setRobotLinks(std::span<const Eigen::Isometry3d> X_RL) { self_.setPose(X_RL); }
  void reset() {
    filter_.reset();
    gate_.reset();
    region_ = cv::Rect();
  }
  // The region prepare() will match next (empty = the whole image).
  const cv::Rect& nextRegion() const { return region_; }

 private:
  int usableKeypoints(const Keypoints2D& keypoints) const;
  void updateRegion(const Keypoints2D& keypoints);

  struct Prepared {
    double t = 0.0;
    RectifyStatus rectify = RectifyStatus::kOk;
    bool rectification_recomputed = false;
    bool disparity = false;
  };
  StereoParams params_;
  Prepared prepared_;
  cv::Rect region_;  // where the next frame's disparity is needed (rectified left, px)
  Rectifier rectifier_;
  std::unique_ptr<DisparityMatcher> matcher_;
  SkeletonFilter filter_;
  PlausibilityGate gate_;
  SelfModel self_;
  cv::Mat gray_l_, gray_r_, left_rect_, right_rect_, disparity_;
  Skeleton3D raw_;
};

}  // namespace ppsbed::core::stereo
