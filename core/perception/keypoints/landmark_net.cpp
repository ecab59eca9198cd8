#include "core/perception/keypoints/landmark_net.hpp"

#include <algorithm>
#include <cmath>

#include "core/perception/keypoints/model_files.hpp"

namespace ppsbed::core::keypoints {

namespace {
double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-std::clamp(x, -100.0, 100.0))); }
}  // namespace

void refineFromHeatmap(const float* heatmap, int h, int w, int channels,
                       std::vector<Eigen::Vector2d>& points, int kernel, double min_probability) {
  const int offset = (kernel - 1) / 2;
  for (size_t k = 0; k < points.size() && static_cast<int>(k) < channels; ++k) {
    Eigen::Vector2d& p = points[k];
    if (!(p.x() >= 0 && p.x() < 1 && p.y() >= 0 && p.y() < 1)) continue;
    const int col0 = static_cast<int>(p.x() * w), row0 = static_cast<int>(p.y() * h);
    double sum = 0, sum_col = 0, sum_row = 0, peak = 0;
    for (int row = std::max(0, row0 - offset); row < std::min(h, row0 + offset + 1); ++row) {
      for (int col = std::max(0, col0 - offset); col < std::min(w, col0 + offset + 1); ++col) {
        const double prob = sigmoid(heatmap[(static_cast<size_t>(row) * w + col) * channels + k]);
        sum += prob;
        sum_col += prob * col;
        sum_row += prob * row;
        peak = std::max(peak, prob);
      }
    }
    if (peak >= min_probability && sum > 0) p = {sum_col / sum / w, sum_row / sum / h};
  }
}

LandmarkNet::LandmarkNet(const std::string& onnx_path, bool refine_from_heatmap)
    : net_(loadOnnxNet(onnx_path)), refine_(refine_from_heatmap) {
  const auto names = net_.getUnconnectedOutLayersNames();
  for (const auto& n : out_names_) {
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      throw ModelFileError("pose model " + onnx_path + " has no output " + n +
                           " (made by an older converter?): delete it and run "
                           "tools/pose/fetch_models");
    }
  }
}

LandmarkNetOutput LandmarkNet::run(const cv::Mat& bgr, const Roi& roi) {
  const cv::Mat crop = cropRoi(bgr, roi, kInputSize, cv::BORDER_REPLICATE);
  const cv::Mat blob = cv::dnn::blobFromImage(crop, 1.0 / 255.0, cv::Size(), cv::Scalar(),
                                              /*swapRB=*/true, /*crop=*/false, CV_32F);
  net_.setInput(blob);
  std::vector<cv::Mat> outs;
  net_.forward(outs, out_names_);
  const int hm_size = kInputSize / 4;
  if (outs[0].total() != 5 * kNumModelPoints || outs[1].total() != 1 ||
      outs[2].total() != static_cast<size_t>(hm_size * hm_size * kNumModelPoints)) {
    throw ModelFileError("pose landmark outputs have unexpected sizes (" +
                         std::to_string(outs[0].total()) +
                         "): rebuild the models with tools/pose/fetch_models");
  }
  const float* r = outs[0].ptr<float>();
  std::vector<Eigen::Vector2d> xy(kNumModelPoints);
  for (int k = 0; k < kNumModelPoints; ++k)
    xy[k] = {r[5 * k] / kInputSize, r[5 * k + 1] / kInputSize};
  if (refine_) refineFromHeatmap(outs[2].ptr<float>(), hm_size, hm_size, kNumModelPoints, xy);
  LandmarkNetOutput out;
  const double scale = roi.side_px / kInputSize;
  for (int k = 0; k < kNumModelPoints; ++k) {
    Landmark& l = out.points[k];
    const float* p = r + 5 * k;
    l.uv_px = cropToImage(roi, kInputSize, xy[k] * kInputSize);
    l.z = p[2] * scale;
    l.visibility = sigmoid(p[3]);
    l.presence = sigmoid(p[4]);
  }
  const double flag = outs[1].ptr<float>()[0];
  out.pose_presence = std::isfinite(flag) ? flag : 0.0;
  return out;
}

}  // namespace ppsbed::core::keypoints
