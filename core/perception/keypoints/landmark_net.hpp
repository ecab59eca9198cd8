#pragma once
// BlazePose's landmark network (pose_landmark_{lite,full,heavy}.onnx) on one ROI.
//
// The ROI is cropped to 256 × 256 RGB scaled to [0, 1] (border pixels replicated). Output
// [1, 195] = 39 points × (x, y, z, visibility logit, presence logit), x/y in crop pixels;
// points 33–38 are auxiliary (33, 34 give the next frame's ROI). A second output [1, 1] is
// the pose presence flag (already a probability).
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

class LandmarkNet {
 public:
  static constexpr int kInputSize = 256;
  // Throws ModelFileError when the model cannot be loaded.
  explicit LandmarkNet(const std::string& onnx_path);
  LandmarkNetOutput run(const cv::Mat& bgr, const Roi& roi);

 private:
  cv::dnn::Net net_;
  std::vector<cv::String> out_names_{"Identity", "Identity_1"};
};

}  // namespace ppsbed::core::keypoints
