#include "core/perception/stereo/stereo_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ppsbed::core::stereo {
namespace {

void toGray(const cv::Mat& in, cv::Mat& out, const char* what) {
  if (in.type() == CV_8UC3)
    cv::cvtColor(in, out, cv::COLOR_BGR2GRAY);
  else if (in.type() == CV_8UC1)
    out = in;
  else
    throw StereoInputError(std::string("stereo: ") + what +
                           " image must be CV_8UC3 (BGR) or CV_8UC1, got type " +
                           std::to_string(in.type()));
}

}  // namespace

const char* frameStatusName(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNoKeypoints:
      return "no 2D keypoints";
    case FrameStatus::kDegenerateEyes:
      return "degenerate eye poses";
    case FrameStatus::kNo3D:
      return "no 3D this frame";
  }
  return "?";
}

StereoPipeline::StereoPipeline(const StereoParams& params,
                               std::unique_ptr<DisparityMatcher> matcher)
    : params_(params),
      rectifier_(params.rectify),
      matcher_(matcher ? std::move(matcher) : makeSgbmMatcher(params.sgbm)),
      filter_(params.skeleton),
      gate_(params.plausibility) {}

void StereoPipeline::prepare(const StereoFrame& frame, bool compute_disparity) {
  checkIntrinsics(frame.intrinsics);
  checkImageMatches(frame.intrinsics, frame.left, "left");
  checkImageMatches(frame.intrinsics, frame.right, "right");
  prepared_ = Prepared{};
  prepared_.t = frame.t;
  const int before = rectifier_.recomputeCount();
  prepared_.rectify = rectifier_.update(frame.intrinsics, frame.X_RCl, frame.X_RCr);
  prepared_.rectification_recomputed = rectifier_.recomputeCount() != before;
  if (prepared_.rectify != RectifyStatus::kOk || !compute_disparity) return;
  toGray(frame.left, gray_l_, "left");
  toGray(frame.right, gray_r_, "right");
  rectifier_.remap(gray_l_, gray_r_, left_rect_, right_rect_);
  matcher_->setRegion(region_);
  matcher_->compute(left_rect_, right_rect_, disparity_);
  prepared_.disparity = true;
}

FrameReport StereoPipeline::finish(const Keypoints2D& keypoints, Skeleton3D& skeleton,
                                   Obstacles& obstacles) {
  FrameReport report;
  report.rectification_recomputed = prepared_.rectification_recomputed;
  const int usable = usableKeypoints(keypoints);
  for (auto& p : raw_.points) p = Keypoint3D{};
  raw_.t = prepared_.t;
  if (prepared_.rectify != RectifyStatus::kOk || usable == 0 || !prepared_.disparity) {
    report.status = prepared_.rectify != RectifyStatus::kOk ? FrameStatus::kDegenerateEyes
                                                            : FrameStatus::kNoKeypoints;
    region_ = cv::Rect();
    filter_.updateEmpty(prepared_.t, skeleton, report.keypoint_status);
    makeObstacles(skeleton, params_.skeleton, obstacles);
    return report;
  }
  Keypoints2D kp = keypoints;
  kp.t = prepared_.t;
  updateRegion(kp);
  measureSkeleton(rectifier_, disparity_, kp, params_.skeleton, raw_, report.measure);
  for (int k = 0; k < kNumKeypoints; ++k) kp.points[k].uv_px = report.measure.uv_px[k];
  report.measured = raw_;
  for (int k = 0; k < kNumKeypoints; ++k)
    if (raw_.points[k].valid) report.self_m[k] = self_.distance(raw_.points[k].p_R);
  gate_.apply(kp, rectifier_, disparity_, raw_, report.plausibility, &self_);
  for (int k = 0; k < kNumKeypoints; ++k)
    if (gate_.endsHold(k)) filter_.release(k);
  std::array<bool, kNumKeypoints> corrected;
  report.limbs_corrected = applyLimbConstraints(raw_.points, params_.skeleton.limbs, corrected);
  filter_.update(raw_, skeleton, report.keypoint_status);
  makeObstacles(skeleton, params_.skeleton, obstacles);
  report.status = report.measure.measured > 0 ? FrameStatus::kOk : FrameStatus::kNo3D;
  return report;
}

FrameReport StereoPipeline::process(const StereoFrame& frame, const Keypoints2D& keypoints,
                                    Skeleton3D& skeleton, Obstacles& obstacles) {
  // Serially the disparity is needed only when some keypoint can use it.
  prepare(frame, usableKeypoints(keypoints) > 0);
  return finish(keypoints, skeleton, obstacles);
}

void StereoPipeline::updateRegion(const Keypoints2D& keypoints) {
  region_ = cv::Rect();  // the whole image
  if (params_.roi_margin_px <= 0) return;
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (const Keypoint2D& k : keypoints.points) {
    if (!usableKeypoint(k, params_.skeleton)) continue;
    const Eigen::Vector2d r = rectifier_.rectifyLeftPixel(k.uv_px);
    if (!r.allFinite()) continue;
    u0 = std::min(u0, r.x());
    v0 = std::min(v0, r.y());
    u1 = std::max(u1, r.x());
    v1 = std::max(v1, r.y());
  }
  const double grow = params_.roi_margin_px + params_.skeleton.window / 2 + 1;
  const cv::Rect image(0, 0, left_rect_.cols, left_rect_.rows);
  if (u1 < u0) return;
  const auto lo = [](double x) { return static_cast<int>(std::floor(std::max(x, -1e6))); };
  const auto hi = [](double x) { return static_cast<int>(std::ceil(std::min(x, 1e6))); };
  region_ = cv::Rect(cv::Point(lo(u0 - grow), lo(v0 - grow)),
                     cv::Point(hi(u1 + grow) + 1, hi(v1 + grow) + 1)) &
            image;
}

int StereoPipeline::usableKeypoints(const Keypoints2D& keypoints) const {
  int usable = 0;
  for (const Keypoint2D& kp : keypoints.points) usable += usableKeypoint(kp, params_.skeleton);
  return usable;
}

}  // namespace ppsbed::core::stereo
