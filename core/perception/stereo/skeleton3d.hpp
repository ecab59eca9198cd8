#pragma once
// From 2D keypoints and a disparity map to a filtered 3D skeleton and PPS obstacles.
//
// 1. measureSkeleton(): each 2D keypoint (LEFT original image, px) is mapped into the
//    rectified left image; the disparity is sampled in a window × window box around it with
//    the given step (7 × 7, step 2: offsets −3, −1, 1, 3 → 16 samples); every sample with a
//    disparity whose match lies inside the right image and a depth in (0, max_depth_m] is
//    reprojected with Q, and the keypoint is the mean of those points (the paper's; or of
//    its front-most surface's, or of those near its median depth: WindowSampling), moved
//    to the root frame R with X_RCl'. A hand with no measurement may slide towards its
//    elbow (hand_slide). Fewer than
//    min_valid_samples valid samples, a confidence below min_confidence, or a keypoint
//    outside the rectified image → invalid this frame.
// 2. applyLimbConstraints() (limb_constraints.hpp) on the per-frame measurement.
// 3. SkeletonFilter: per keypoint and coordinate, the median of the last median_window
//    measurements; a keypoint without a measurement keeps its last filtered position for
//    hold_time_s and is then dropped (its history is cleared, it never goes to the origin).
// 4. makeObstacles(): one Obstacle per valid keypoint of the chosen parts: position in R,
//    radius, valence of that part.
// Positions are in R (m); times in s (sim time).
#include <array>

#include "core/msg/messages.hpp"
#include "core/perception/stereo/limb_constraints.hpp"
#include "core/perception/stereo/rectify.hpp"

namespace ppsbed::core::stereo {

inline constexpr int kMaxMedianWindow = 31;
inline constexpr int kMaxWindow = 31;  // px, the sampling window's largest side

// How a keypoint's window samples become its 3D position.
//   kMean   the mean of every valid sample (the paper's skeleton3D);
//   kFront  the mean of the samples on the front-most surface: no farther than band_m
//           behind the nearest sample. A window across a silhouette takes the body, not
//           the room behind it;
//   kMedian the mean of the samples within band_m of the median depth.
enum class WindowSampling { kMean, kFront, kMedian };

struct Skeleton3DParams {
  int window = 7;  // px, odd
  int step = 2;    // px
  WindowSampling sampling = WindowSampling::kMedian;
  double band_m = 0.06;  // depth band of kFront and kMedian (m)
  // A hand without a measurement slides this fraction of the way towards its elbow at most
  // to the first place both eyes see (0: off, the paper's). Near the eyes BlazePose often
  // puts the hand one segment out, on the fingertips at the image border, which the right
  // eye does not see.
  double hand_slide = 0.6;
  // Stereo sees a limb's surface; its keypoint (a joint centre, the hand's centre) lies
  // behind it. On: each measurement moves away from the eye along its ray by the keypoint's
  // kSurfaceDepth (skeleton3d.cpp). Off: the surface point itself (the paper's). Set by
  // perception.profile (no key of its own: the resolved config of other runs stays the same).
  bool surface_to_centre = true;
  double max_depth_m = 5.0;     // valid depth is (0, max_depth_m] along +z of Cl'
  double min_confidence = 0.1;  // 2D keypoints below are dropped (see BlazePoseParams)
  int min_valid_samples = 1;    // of the window's samples
  LimbConstraintParams limbs;
  int median_window = 9;  // frames, 1 … kMaxMedianWindow (1 = no filter)
  // The temporal filter over those frames: kMedian the paper's per-coordinate median (it
  // lags a moving keypoint by about half the window); kTheilSen the same median of the
  // samples each moved to the frame's time by the Theil–Sen velocity (the median of the
  // pairwise slopes), a robust line fit that follows steady motion without lag and
  // outvotes as many outliers (29 % of the window; Sen 1968, JASA 63:1379). Set by
  // perception.profile (near_field: Theil-Sen, paper: median).
  enum class Temporal { kMedian, kTheilSen } temporal = Temporal::kTheilSen;
  double hold_time_s = 0.2;
  double obstacle_radius_m = 0.035;
  std::array<double, kNumKeypoints> valence{};      // θ ∈ [−1, 1] per keypoint, default 0
  std::array<bool, kNumKeypoints> obstacle_part{};  // which keypoints become obstacles
  Skeleton3DParams() { obstacle_part.fill(true); }
};

// How far behind the visible surface each keypoint lies (m): (π/4)·r for a limb of radius
// r — the mean depth of a cylinder's visible half over the window — with r = C / 2π from
// adult circumferences (upper arm 31 cm, elbow 26 cm, thigh 58 cm, knee 38 cm, ankle 23 cm;
// ANSUR II medians, rounded); the hand 3 cm (half its breadth, ≈ 8.5 cm, seen edge-on,
// and half its thickness, ≈ 3 cm, seen flat, averaged); the nose is a surface point.
extern const std::array<double, kNumKeypoints> kSurfaceDepth;

// Whether measureSkeleton uses a 2D keypoint: valid, confident enough and finite.
inline bool usableKeypoint(const Keypoint2D& k, const Skeleton3DParams& p) {
  return k.valid && k.confidence >= p.min_confidence && k.uv_px.allFinite();
}

// Throws StereoInputError naming the field if a parameter is out of range.
void checkSkeleton3DParams(const Skeleton3DParams& p);

// Why a keypoint has (or lacks) a position this frame.
enum class KeypointStatus : int {
  kMeasured = 0,  // measured this frame (and filtered)
  kHeld,          // not measured this frame; last position kept (≤ hold_time_s)
  kLost,          // no position
};

struct MeasureInfo {
  std::array<int, kNumKeypoints> valid_samples{};  // per keypoint, this frame
  // Where each keypoint was measured (left original image, px): its 2D position, or for a
  // hand that slid towards its elbow (hand_slide) the place it slid to.
  std::array<Eigen::Vector2d, kNumKeypoints> uv_px{};
  std::array<bool, kNumKeypoints> slid{};
  int measured = 0;  // keypoints with a 3D measurement
  int inputs = 0;    // 2D keypoints valid and confident
};

// Step 1. `disparity` is the matcher output on the pair rectified by `rectifier` (valid()).
// Writes every entry of `raw` (t = keypoints.t).
void measureSkeleton(const Rectifier& rectifier, const cv::Mat& disparity,
                     const Keypoints2D& keypoints, const Skeleton3DParams& params, Skeleton3D& raw,
                     MeasureInfo& info);

// Step 3: the temporal median filter with hold. State only; no allocation after construction.
class SkeletonFilter {
 public:
  explicit SkeletonFilter(const Skeleton3DParams& params);
  // Feeds one frame's (limb-constrained) measurement at time raw.t and writes the filtered
  // skeleton. A time earlier than the last one resets the filter.
  void update(const Skeleton3D& raw, Skeleton3D& filtered,
              std::array<KeypointStatus, kNumKeypoints>& status);
  // Feeds a frame that has no measurement at all (no keypoints, no rectification).
  void updateEmpty(double t, Skeleton3D& filtered,
                   std::array<KeypointStatus, kNumKeypoints>& status);
  void reset();
  // Ends keypoint k's hold now: not measured at the next update, it is lost, not held.
  void release(int k);

 private:
  struct Track {
    std::array<Eigen::Vector3d, kMaxMedianWindow> history;
    std::array<double, kMaxMedianWindow> times{};
    int count = 0, next = 0;
    bool has_output = false;
    double last_measured_t = 0.0;
    Eigen::Vector3d output = Eigen::Vector3d::Zero();
  };
  void filterTrack(Track& tr, double t) const;
  int window_;
  double hold_;
  Skeleton3DParams::Temporal temporal_;
  bool started_ = false;
  double last_t_ = 0.0;
  std::array<Track, kNumKeypoints> tracks_;
};

// Step 4. Clears and fills `obstacles` (capacity reserved by the caller keeps it allocation
// free), t = skeleton.t.
void makeObstacles(const Skeleton3D& skeleton, const Skeleton3DParams& params,
                   Obstacles& obstacles);

}  // namespace ppsbed::core::stereo
