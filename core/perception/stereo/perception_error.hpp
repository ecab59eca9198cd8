#pragma once
// Perception error, measured against the simulator's true keypoints (passed in as data):
// per keypoint, the 3D error (root frame R, m), the 2D error (left original image, px) and
// the dropout rate. One PerceptionErrorFrame per frame for the time series, and running
// statistics for summary.json. Values that do not exist this frame are −1, never NaN.
#include <array>
#include <vector>

#include "core/msg/messages.hpp"

namespace ppsbed::core::stereo {

struct PerceptionErrorFrame {
  double t = 0.0;
  std::array<double, kNumKeypoints> error3d_m;   // |p_est − p_true|, −1 if either is missing
  std::array<double, kNumKeypoints> error2d_px;  // |uv_est − uv_true|, −1 if either is missing
  PerceptionErrorFrame() {
    error3d_m.fill(-1.0);
    error2d_px.fill(-1.0);
  }
};

struct ErrorStats {
  int n = 0;
  double mean = 0.0, rms = 0.0, median = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;  // 0 when n = 0
};

// The range bins of the per-range statistics: nearer than 0.3 m, 0.3–0.5 m, from 0.5 m (the
// issue's bins for the hand), a keypoint's range being its true distance from the camera.
inline constexpr std::array<double, 2> kRangeEdges = {0.3, 0.5};
inline constexpr int kNumRangeBins = 3;
inline constexpr std::array<const char*, kNumRangeBins> kRangeBinNames = {"<0.3", "0.3-0.5",
                                                                          ">=0.5"};
struct RangeErrorSummary {
  int frames_true = 0, frames_estimated = 0;
  double dropout_rate = 0.0;
  // Over the frames whose keypoint is wholly in view (add()'s `wholly_in_view`; for a hand:
  // its wrist and its fingertip inside the image too), which sets a miss of the network
  // apart from a hand that is leaving the image.
  int frames_in_view = 0, estimated_in_view = 0;
  double dropout_in_view = 0.0;
  ErrorStats error3d_m;
};

struct KeypointErrorSummary {
  int frames_true = 0;        // frames where the true 3D keypoint exists
  int frames_estimated = 0;   // ... and the estimate has a 3D position
  double dropout_rate = 0.0;  // 1 − frames_estimated / frames_true (0 when frames_true = 0)
  int frames_true2d = 0, frames_estimated2d = 0;
  double dropout_rate2d = 0.0;
  ErrorStats error3d_m, error2d_px;
  std::array<RangeErrorSummary, kNumRangeBins> by_range;  // when add() got the camera
};

// The bound the perception targets put on the p99 error of what the PPS gets (m): counts of
// the hidden-truth estimates at least this far off are reported against it.
inline constexpr double kPassedErrorBound_m = 0.25;

// Whether a true keypoint marked invalid still carries its position: kScored when it is
// hidden (behind the robot's arm, outside the image) rather than absent, so that an estimate
// passed on for it is scored too, apart from the seen ones (hidden3d()).
enum class HiddenTruth { kAbsent, kScored };

class PerceptionErrorLog {
 public:
  // Reserves room for `expected_frames` samples per keypoint.
  explicit PerceptionErrorLog(int expected_frames = 0);
  // One frame: the estimates and the truth (a true keypoint with valid = false does not
  // exist this frame, e.g. outside the image or occluded, and counts for nothing).
  // With `p_R_camera` (the camera's centre) the samples are also binned by range, and with
  // `wholly_in_view` (per keypoint: all of it inside the image) each bin also counts the
  // dropout over the frames where that is true. With HiddenTruth::kScored an estimate of a
  // keypoint whose truth is hidden is scored against that truth's position in hidden3d()
  // (the frame's error3d_m stays −1: the per-keypoint statistics are of seen parts).
  PerceptionErrorFrame add(const Skeleton3D& estimate, const Skeleton3D& truth,
                           const Keypoints2D& estimate2d, const Keypoints2D& truth2d,
                           const Eigen::Vector3d* p_R_camera = nullptr,
                           const std::array<bool, kNumKeypoints>* wholly_in_view = nullptr,
                           HiddenTruth hidden = HiddenTruth::kAbsent);
  int frames() const { return frames_; }
  KeypointErrorSummary summary(Keypoint k) const;
  // The 3D errors of every keypoint together (truth seen).
  ErrorStats pooled3d() const;
  // The 3D errors of the estimates passed on while the truth was hidden (kScored): what the
  // network guessed for a part it could not see, and stereo measured wherever that fell.
  ErrorStats hidden3d(Keypoint k) const;
  // How many of them were at least `error_m` off (all keypoints when k is not given).
  int hiddenAtLeast(double error_m) const;
  int hiddenAtLeast(Keypoint k, double error_m) const;
  ErrorStats pooledHidden3d() const;
  // Every estimate passed on, seen or hidden: the error of all that the PPS gets.
  ErrorStats pooledPassed3d() const;
  // For the hidden ones: their distance to the true skeleton (skeleton_distance.hpp), near
  // for a guess that fell on another part of the person, far for one on the robot or room.
  ErrorStats hiddenOffSkeleton() const;
  int hiddenOffSkeletonAtLeast(double distance_m) const;

 private:
  int frames_ = 0;
  std::array<int, kNumKeypoints> true3d_{}, est3d_{}, true2d_{}, est2d_{};
  std::array<std::vector<double>, kNumKeypoints> e3d_, e2d_, e3d_hidden_;
  std::vector<double> hidden_off_skeleton_;
  struct RangeBin {
    int true3d = 0, est3d = 0;
    int in_view = 0, est_in_view = 0;
    std::vector<double> e3d;
  };
  std::array<std::array<RangeBin, kNumRangeBins>, kNumKeypoints> by_range_;
};

// Percentiles are nearest-rank: the smallest sample with at least that share at or below it.
ErrorStats computeStats(std::vector<double> samples);

}  // namespace ppsbed::core::stereo
