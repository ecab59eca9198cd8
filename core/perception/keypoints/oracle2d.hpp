#pragma once
// The oracle2d backend: the true keypoints (projected by the renderer) with seeded pixel noise
// and dropout, fed to the same stereo pipeline as BlazePose, to separate the network's errors
// from the rest of perception.
//
// Per frame and per keypoint, in core::Keypoint order, exactly three engine outputs are drawn
// (so one keypoint's visibility does not shift another's noise): u (dropout), and one
// Box–Muller pair (noise in u and v). A visible keypoint is dropped when u < dropout; else it
// is reported at true + noise_px · (z0, z1), confidence 1. Invisible keypoints are invalid.
#include <cstdint>
#include <random>

#include "core/perception/keypoints/estimator.hpp"

namespace ppsbed::core::keypoints {

struct Oracle2DParams {
  double noise_px = 1.0;  // standard deviation of the pixel noise per axis (≥ 0)
  double dropout = 0.0;   // probability that a visible keypoint is missed, [0, 1]
  std::uint64_t seed = 1;
};

class Oracle2D : public Keypoints2DEstimator {
 public:
  // Throws std::invalid_argument on a negative noise or a dropout outside [0, 1].
  explicit Oracle2D(const Oracle2DParams& params);
  // Throws std::invalid_argument when input.truth is missing.
  KeypointsOutput estimate(const KeypointsInput& input) override;
  // Restarts the random sequence from the seed.
  void reset() override { rng_.seed(params_.seed); }
  const char* backendName() const override { return "oracle2d"; }

 private:
  Oracle2DParams params_;
  std::mt19937_64 rng_;
};

}  // namespace ppsbed::core::keypoints
