#pragma once
// BlazePose's person detector (pose_detection.onnx): finds people in a whole image.
//
// The image is letterboxed into a 224 × 224 RGB square scaled to [−1, 1]. The network scores
// 2254 SSD anchors (strides 8, 16, 32, 32, 32; 2 anchors per cell per layer at the cell
// centres, unit size) and regresses per anchor 12 numbers in 224-pixel units: box centre
// offset, box size, and 4 keypoints (0: hip centre, 1: a point whose distance and direction
// from the hip centre set the body's scale and rotation, 2–3: unused here). Scores are
// logits (clipped to ±100, then a sigmoid). Overlapping detections are merged by weighted
// non-maximum suppression (IoU > 0.3).
#include <Eigen/Core>
#include <array>
#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

namespace ppsbed::core::keypoints {

// One detected person; positions in continuous image coordinates (pixels; the top-left
// pixel spans [0, 1]²).
struct PoseDetection {
  double score = 0.0;  // [0, 1]
  Eigen::Vector2d box_centre_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d box_size_px = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 4> keypoints_px{};
};

// An SSD anchor centre in the normalised [0, 1]² square of the detector's input.
struct Anchor {
  double x = 0.0, y = 0.0;
};
// The 2254 anchors in the network's output order.
std::vector<Anchor> blazePoseDetectorAnchors();

// Decodes the raw outputs (boxes [N × 12], score logits [N]) for the given anchors into
// detections in the normalised input square (unit = input side), keeping scores ≥ min_score.
std::vector<PoseDetection> decodeDetections(const float* boxes, const float* logits,
                                            const std::vector<Anchor>& anchors, double input_size,
                                            double min_score);

// Weighted non-maximum suppression (MediaPipe's WEIGHTED): the best-scoring detection absorbs
// all that overlap it by IoU > iou_threshold, its box and keypoints becoming their
// score-weighted mean. Sorted by decreasing score.
std::vector<PoseDetection> weightedNms(std::vector<PoseDetection> detections, double iou_threshold);

class PoseDetector {
 public:
  static constexpr int kInputSize = 224;
  // Throws ModelFileError when the model cannot be loaded.
  PoseDetector(const std::string& onnx_path, double min_score);
  // People in `bgr` (CV_8UC3), best first; empty when nobody is found.
  std::vector<PoseDetection> detect(const cv::Mat& bgr);

 private:
  cv::dnn::Net net_;
  std::vector<Anchor> anchors_;
  std::vector<cv::String> out_names_{"Identity", "Identity_1"};
  double min_score_;
};

}  // namespace ppsbed::core::keypoints
