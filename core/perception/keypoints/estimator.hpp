#pragma once
// The interface of the 2D keypoint stage (phase 1 of the paper's perception): the paper's
// 13 human keypoints in the left camera image, in pixels (u right, v down, OpenCV
// pixel-index convention: the centre of the top-left pixel is (0, 0)).
//
// Backends: BlazePose (a real pose network on the image; blazepose.hpp) and oracle2d (the true
// keypoints with noise, dropout; oracle2d.hpp). Both take the same input and give the same
// output, so the rest of perception cannot tell them apart.
//
// Latency is not applied here: the output is stamped with the input's time `t`; the runner
// delays every perception result uniformly in sim time (`perception.keypoints.latency_s`,
// with DelayLine from delay_line.hpp), whatever the backend.
#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "core/msg/messages.hpp"
#include "core/perception/keypoints/landmarks.hpp"
#include "core/perception/keypoints/roi.hpp"

namespace ppsbed::core::keypoints {

// The true projection of one keypoint into the left image (filled by the runner from the
// renderer; core knows nothing of the simulator).
struct TrueKeypoint2D {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // pixels, pixel-index convention
  bool visible = false;  // in the image and not hidden (as the renderer decides)
};
struct TrueKeypoints2D {
  std::array<TrueKeypoint2D, kNumKeypoints> points{};  // core::Keypoint order
};

struct KeypointsInput {
  double t = 0.0;                        // sim time of the image (s)
  cv::Mat left_bgr;                      // CV_8UC3; needed by blazepose
  std::optional<TrueKeypoints2D> truth;  // needed by oracle2d
};

// Why a frame has no person.
enum class KeypointsStatus { kOk, kNoPerson };

struct KeypointsOutput {
  Keypoints2D keypoints;  // t = input t; invalid points have valid = false
  KeypointsStatus status = KeypointsStatus::kNoPerson;
  // BlazePose details (debug, overlays); defaults for oracle2d.
  bool detector_ran = false;
  double detection_score = 0.0;        // of the detection that seeded the ROI, when it ran
  double pose_presence = 0.0;          // the landmark network's pose flag
  Roi roi;                             // the ROI the landmarks were found in (continuous pixels)
  std::optional<Landmarks> landmarks;  // all 33 BlazePose landmarks
};

class Keypoints2DEstimator {
 public:
  virtual ~Keypoints2DEstimator() = default;
  // Keypoints of one frame. Throws std::invalid_argument on unusable input (empty image,
  // wrong type, missing truth for oracle2d). "No person" is a normal result.
  virtual KeypointsOutput estimate(const KeypointsInput& input) = 0;
  // Forgets the tracking state (the next frame starts from scratch).
  virtual void reset() = 0;
  virtual const char* backendName() const = 0;
};

}  // namespace ppsbed::core::keypoints
