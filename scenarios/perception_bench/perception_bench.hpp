#pragma once
// The perception benchmark's run: every approach, frame by frame, through the whole camera
// pipeline as the runner wires it — render (sim/render) → 2D keypoints (BlazePose or
// oracle2d) → stereo (rectify, SGBM, skeleton3D, the plausibility stage) — serially, each
// approach starting from a reset network and filter. Each frame's passed skeleton (what
// the PPS would get) is scored against the anatomical truth (scenarios/anatomical_truth.hpp;
// the hands at the configured perception.pose.hand_point), which is also what oracle2d gets.
//
// Deterministic: the same setup and build give the same samples (the wall and CPU times
// aside). Run time: one render, one network pass and one stereo stage per frame, about
// 0.1 s a frame on the 2-core machine with BlazePose lite (setup.approaches ×
// scheduledFrames() frames).
#include <array>
#include <functional>
#include <vector>

#include "core/msg/body.hpp"
#include "core/perception/stereo/plausibility.hpp"
#include "scenarios/perception_bench/bench_setup.hpp"

namespace ppsbed::scenarios::bench {

// One keypoint in one frame. Values that do not exist are −1.
struct KeypointSample {
  double range_m = -1.0;           // true distance from the left camera centre
  bool visible = false;            // the truth is in the left image and not hidden (rendered depth)
  double error2d_px = -1.0;        // |uv − projection of the truth|, when a 2D keypoint came
  double error3d_m = -1.0;         // |p passed − truth|, when a 3D keypoint was passed on
  double hidden_error3d_m = -1.0;  // the same while the truth is not visible (a guessed part)
  double depth_error_m = 0.0;      // (p passed − truth) along the left camera's optical axis
  double to_centre_m = -1.0;       // hands: |p passed − the hand's centre|
  double to_tip_m = -1.0;          // hands: |p passed − the hand's extremity|
  int dropped = -1;  // the plausibility stage's reason (Implausible) this frame, or −1
  core::stereo::KeypointStatus status = core::stereo::KeypointStatus::kLost;  // after the filter
};

struct FrameRecord {
  int approach = 0;  // index into setup.approaches
  int frame = 0;
  double t = 0.0;             // s, from the approach's start
  double part_range_m = 0.0;  // the approaching part's scheduled range
  std::array<KeypointSample, core::kNumKeypoints> keypoints{};
  core::stereo::PlausibilityCounts rejected;  // this frame's plausibility decisions
  // Wall-clock and process CPU time (s) of the stages: the only values that vary.
  double render_s = 0, keypoints_s = 0, stereo_s = 0;
  double render_cpu_s = 0, keypoints_cpu_s = 0, stereo_cpu_s = 0;
};

struct BenchResult {
  std::vector<FrameRecord> frames;
};

// Runs the benchmark; `progress(done, total)` is called after every frame (may be empty).
BenchResult runPerceptionBench(const BenchSetup& setup,
                               const std::function<void(int, int)>& progress = {});

}  // namespace ppsbed::scenarios::bench
