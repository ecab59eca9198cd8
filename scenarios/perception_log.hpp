#pragma once
// perception.csv: what the camera perception did with every keypoint of every frame, so
// that a wrong keypoint passed to the PPS can be traced to its cause. One row per camera
// frame and keypoint (runs with camera perception only; oracle runs write no such file):
//
//   t, keypoint, visible (the truth is in the left image and not hidden), in_view (all of it
//   in the image: a hand's wrist and fingertip too, anatomical_truth.hpp), range_m (true
//   distance from the left eye), true_{x,y,z} (the rig's anatomy, R), true_u, true_v (its
//   pixel in the left original image), conf, u, v (the
//   network's keypoint, left original image, px; empty when not valid), samples (valid
//   disparity samples of its window), meas_{x,y,z} (skeleton3D's measurement this frame,
//   before the plausibility stage), meas_range_m (its distance from the left eye), decision
//   (`passed`, a drop reason of plausibility.hpp, `unmeasured`, or `none` without a usable 2D
//   keypoint), status (measured / held / lost: the filter's output), out_{x,y,z} (the position
//   passed to the PPS), error_m (|out − true| where both exist), self_m (the measured point's
//   signed distance to the robot's own body, self_model.hpp).
//
// Empty cells where a value does not exist. Fixed formats: the same run gives the same bytes.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/msg/messages.hpp"
#include "core/perception/stereo/stereo_pipeline.hpp"
#include "scenarios/atomic_file.hpp"

namespace ppsbed::scenarios {

// One frame as the log needs it (all references valid for the call only).
struct PerceptionLogFrame {
  double t = 0.0;
  const core::Skeleton3D* truth = nullptr;            // valid = visible in the left image
  const core::Keypoints2D* truth2d = nullptr;         // the truth's pixels
  const core::Keypoints2D* keypoints = nullptr;       // the network's
  const core::stereo::FrameReport* report = nullptr;  // with the measurement before the gate
  const core::Skeleton3D* output = nullptr;           // filtered: what the PPS gets
  const std::array<bool, core::kNumKeypoints>* in_view = nullptr;  // whollyInView(); null: visible
  std::optional<Eigen::Vector3d> p_R_camera;
};

class PerceptionLog {
 public:
  explicit PerceptionLog(const std::string& path);
  void add(const PerceptionLogFrame& f);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  std::string buf_;
};

// The decision column's text for keypoint k of a frame's report: "passed", the reason the
// plausibility stage dropped it, "unmeasured" (2D keypoint, no 3D) or "none" (no usable 2D).
std::string perceptionDecision(const core::stereo::FrameReport& report, bool usable2d,
                               bool measured, int k);

}  // namespace ppsbed::scenarios
