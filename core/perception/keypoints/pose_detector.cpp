#include "core/perception/keypoints/pose_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/perception/keypoints/model_files.hpp"
#include "core/perception/keypoints/roi.hpp"

namespace ppsbed::core::keypoints {

std::vector<Anchor> blazePoseDetectorAnchors() {
  // MediaPipe's SsdAnchorsCalculator with fixed_anchor_size: consecutive layers of the same
  // stride share one grid; each layer puts 2 anchors (aspect 1 and the interpolated scale) on
  // every cell, all at the cell centre (offset 0.5).
  const int strides[] = {8, 16, 32, 32, 32};
  std::vector<Anchor> anchors;
  for (size_t layer = 0; layer < 5;) {
    size_t last = layer;
    while (last + 1 < 5 && strides[last + 1] == strides[layer]) ++last;
    const int per_cell = 2 * static_cast<int>(last - layer + 1);
    const int grid = (PoseDetector::kInputSize + strides[layer] - 1) / strides[layer];
    for (int y = 0; y < grid; ++y)
      for (int x = 0; x < grid; ++x)
        for (int k = 0; k < per_cell; ++k) anchors.push_back({(x + 0.5) / grid, (y + 0.5) / grid});
    layer = last + 1;
  }
  return anchors;
}

std::vector<PoseDetection> decodeDetections(const float* boxes, const float* logits,
                                            const std::vector<Anchor>& anchors, double input_size,
                                            double min_score) {
  std::vector<PoseDetection> out;
  for (size_t i = 0; i < anchors.size(); ++i) {
    const double logit = std::clamp(static_cast<double>(logits[i]), -100.0, 100.0);
    const double score = 1.0 / (1.0 + std::exp(-logit));
    if (!(score >= min_score)) continue;
    const float* r = boxes + 12 * i;
    PoseDetection d;
    d.score = score;
    d.box_centre_px = {r[0] / input_size + anchors[i].x, r[1] / input_size + anchors[i].y};
    d.box_size_px = {r[2] / input_size, r[3] / input_size};
    for (int k = 0; k < 4; ++k)
      d.keypoints_px[k] = {r[4 + 2 * k] / input_size + anchors[i].x,
                           r[5 + 2 * k] / input_size + anchors[i].y};
    out.push_back(d);
  }
  return out;
}

namespace {
double iou(const PoseDetection& a, const PoseDetection& b) {
  const Eigen::Vector2d a0 = a.box_centre_px - a.box_size_px / 2,
                        a1 = a.box_centre_px + a.box_size_px / 2;
  const Eigen::Vector2d b0 = b.box_centre_px - b.box_size_px / 2,
                        b1 = b.box_centre_px + b.box_size_px / 2;
  const double w = std::min(a1.x(), b1.x()) - std::max(a0.x(), b0.x());
  const double h = std::min(a1.y(), b1.y()) - std::max(a0.y(), b0.y());
  if (w <= 0 || h <= 0) return 0.0;
  const double inter = w * h;
  const double uni = a.box_size_px.prod() + b.box_size_px.prod() - inter;
  return uni > 0 ? inter / uni : 0.0;
}
}  // namespace

std::vector<PoseDetection> weightedNms(std::vector<PoseDetection> dets, double iou_threshold) {
  std::stable_sort(dets.begin(), dets.end(),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
  std::vector<PoseDetection> out;
  while (!dets.empty()) {
    const PoseDetection best = dets.front();
    std::vector<PoseDetection> rest;
    PoseDetection merged = best;
    merged.box_centre_px.setZero();
    merged.box_size_px.setZero();
    for (auto& k : merged.keypoints_px) k.setZero();
    double weight = 0.0;
    for (const auto& d : dets) {
      if (iou(best, d) > iou_threshold || &d == &dets.front()) {
        weight += d.score;
        merged.box_centre_px += d.score * d.box_centre_px;
        merged.box_size_px += d.score * d.box_size_px;
        for (int k = 0; k < 4; ++k) merged.keypoints_px[k] += d.score * d.keypoints_px[k];
      } else {
        rest.push_back(d);
      }
    }
    merged.box_centre_px /= weight;
    merged.box_size_px /= weight;
    for (auto& k : merged.keypoints_px) k /= weight;
    out.push_back(merged);
    dets = std::move(rest);
  }
  return out;
}

PoseDetector::PoseDetector(const std::string& onnx_path, double min_score)
    : net_(loadOnnxNet(onnx_path)), anchors_(blazePoseDetectorAnchors()), min_score_(min_score) {}

std::vector<PoseDetection> PoseDetector::detect(const cv::Mat& bgr) {
  const Roi box = letterboxRoi(bgr.cols, bgr.rows);
  const cv::Mat crop = cropRoi(bgr, box, kInputSize, cv::BORDER_CONSTANT);
  const cv::Mat blob = cv::dnn::blobFromImage(crop, 1.0 / 127.5, cv::Size(), cv::Scalar::all(127.5),
                                              /*swapRB=*/true, /*crop=*/false, CV_32F);
  net_.setInput(blob);
  std::vector<cv::Mat> outs;
  net_.forward(outs, out_names_);
  const cv::Mat& boxes = outs[0];
  const cv::Mat& logits = outs[1];
  if (boxes.total() != anchors_.size() * 12 || logits.total() != anchors_.size()) {
    throw ModelFileError("pose detector outputs have unexpected sizes (" +
                         std::to_string(boxes.total()) + ", " + std::to_string(logits.total()) +
                         "): rebuild the models with tools/pose/fetch_models");
  }
  auto dets = weightedNms(
      decodeDetections(boxes.ptr<float>(), logits.ptr<float>(), anchors_, kInputSize, min_score_),
      0.3);
  // Normalised letterbox square -> continuous image coordinates.
  for (auto& d : dets) {
    const auto to_image = [&](const Eigen::Vector2d& q) { return cropToImage(box, 1, q); };
    d.box_centre_px = to_image(d.box_centre_px);
    d.box_size_px *= box.side_px;
    for (auto& k : d.keypoints_px) k = to_image(k);
  }
  return dets;
}

}  // namespace ppsbed::core::keypoints
