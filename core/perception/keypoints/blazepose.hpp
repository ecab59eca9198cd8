#pragma once
// The BlazePose backend: detector -> rotated ROI -> landmark network -> 33 landmarks -> the
// paper's 13 keypoints.
//
// Tracking (as MediaPipe's pose tracking): after a frame whose pose flag is at least
// `pose_presence_min`, the next ROI comes from the auxiliary landmarks 33/34 and the detector
// does not run; when the flag drops below it (tracking lost), the detector runs again in the
// same frame and the landmark network is retried once on its ROI.
// A keypoint is valid when its landmark's visibility is at least `visibility_min` and it lies
// inside the image; its confidence is the visibility. With hand_point kCentre a hand is the
// midpoint of its index and little-finger landmarks, with the smaller of their visibilities;
// when either is not visible enough or the midpoint is outside the image, the wrist's
// landmark (near range: BlazePose then often puts the whole hand one segment out, the
// "wrist" on the fingers and the knuckles beyond them).
#include <memory>
#include <optional>
#include <string>

#include "core/perception/keypoints/estimator.hpp"
#include "core/perception/keypoints/landmark_net.hpp"
#include "core/perception/keypoints/model_files.hpp"
#include "core/perception/keypoints/pose_detector.hpp"

namespace ppsbed::core::keypoints {

struct BlazePoseParams {
  LandmarkModel model = LandmarkModel::kLite;
  std::string model_dir;  // empty: poseModelDir()'s default
  int threads = 2;        // OpenCV threads (cv::setNumThreads, process-wide)
  double detector_score_min = 0.5;
  double pose_presence_min = 0.5;
  // Low on purpose: a hand hanging at the body's side, seen but at 0.2-0.4 "visibility", is
  // 3-8 px off; the plausibility stage, not the network's own doubt, decides what passes
  // (its `unconfirmed` check holds back the network's guesses). The paper profile: 0.5.
  double visibility_min = 0.1;
  bool refine_from_heatmap = true;            // MediaPipe's heatmap refinement of the landmarks
  HandPoint hand_point = HandPoint::kCentre;  // landmarks.hpp
  // The tracked ROI grows to keep this frame's wrist and hand landmarks inside it (10 %
  // margin) instead of only the body's box from landmarks 33/34.
  bool roi_keep_hands = false;
};

class BlazePose : public Keypoints2DEstimator {
 public:
  // Loads both networks; throws ModelFileError naming the missing/corrupt file.
  explicit BlazePose(const BlazePoseParams& params);
  KeypointsOutput estimate(const KeypointsInput& input) override;
  void reset() override { tracked_roi_.reset(); }
  const char* backendName() const override { return "blazepose"; }
  // Whether the next frame will be tracked (no detector run).
  bool tracking() const { return tracked_roi_.has_value(); }
  const BlazePoseParams& params() const { return params_; }

 private:
  BlazePoseParams params_;
  PoseDetector detector_;
  LandmarkNet landmarks_;
  std::optional<Roi> tracked_roi_;
};

// Checks an image for the image backends: throws std::invalid_argument when it is empty or
// not 8-bit 3-channel BGR.
void checkBgrImage(const cv::Mat& image);

}  // namespace ppsbed::core::keypoints
