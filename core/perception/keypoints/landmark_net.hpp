#pragma once
// BlazePose's landmark network (pose_landmark_{lite,full,heavy}.onnx) on one ROI.
//
// The ROI is cropped to 256 × 256 RGB scaled to [0, 1] (border pixels replicated). Output
// [1, 195] = 39 points × (x, y, z, visibility logit, presence logit), x/y in crop pixels;
// points 33–38 are auxiliary (33, 34 give the next frame's ROI). A second output [1, 1] is
// the pose presence flag (already a probability). A third, [1, 64, 64, 39], holds one heatmap
// (logits) per point; as in MediaPipe's pose graph, each point's x/y is refined to the
// heatmap-weighted mean of the 7 × 7 cells around it when the window's peak probability is at
// least 0.5 (refineFromHeatmap).
#include <array>
#include <opencv2/dnn.hpp>
#include <string>

#include "core/perception/keypoints/landmarks.hpp"
#include "core/perception/keypoints/roi.hpp"

namespace ppsbed::core::keypoints {

struct LandmarkNetOutput {
  // All 39 points mapped to continuous image coordinates (pixels); z scaled like x and y.
  std::array<Landmark, kNumModelPoints> points{};
  double pose_presence = 0.0;  // [0, 1]
};

// Heatmap refinement of points given in normalised crop coordinates (x, y in [0, 1]):
// heatmap is H × W × C logits (NHWC, C ≥ number of points). For point k, the cell
// (⌊x W⌋, ⌊y H⌋) and its 7 × 7 neighbourhood (clipped at the edges) give probabilities
// p = sigmoid(logit); if max p ≥ min_probability the point moves to
// (Σ p·col / (W Σ p), Σ p·row / (H Σ p)) — MediaPipe's RefineLandmarksFromHeatmap, which
// weighs cell indices (not centres). Points outside [0, 1)² are left alone.
void refineFromHeatmap(const float* heatmap, int h, int w, int channels,
                       std::vector<Eigen::Vector2d>& points_normalised, int kernel = 7,
                       double min_probability = 0.5);

class LandmarkNet {
 public:
  static constexpr int kInputSize = 256;
  // Throws ModelFileError when the model cannot be loaded or lacks an output.
  explicit LandmarkNet(const std::string& onnx_path, bool refine_from_heatmap = true);
  LandmarkNetOutput run(const cv::Mat& bgr, const Roi& roi);

 private:
  cv::dnn::Net net_;
  bool refine_;
  std::vector<cv::String> out_names_{"Identity", "Identity_1", "Identity_3"};
};

}  // namespace ppsbed::core::keypoints
