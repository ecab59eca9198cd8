#include "core/perception/keypoints/landmark_net.hpp"

#include <cmath>

#include "core/perception/keypoints/model_files.hpp"

namespace ppsbed::core::keypoints {

namespace {
double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-std::clamp(x, -100.0, 100.0))); }
}  // namespace

LandmarkNet::LandmarkNet(const std::string& onnx_path) : net_(loadOnnxNet(onnx_path)) {}

LandmarkNetOutput LandmarkNet::run(const cv::Mat& bgr, const Roi& roi) {
  const cv::Mat crop = cropRoi(bgr, roi, kInputSize, cv::BORDER_REPLICATE);
  const cv::Mat blob = cv::dnn::blobFromImage(crop, 1.0 / 255.0, cv::Size(), cv::Scalar(),
                                              /*swapRB=*/true, /*crop=*/false, CV_32F);
  net_.setInput(blob);
  std::vector<cv::Mat> outs;
  net_.forward(outs, out_names_);
  if (outs[0].total() != 5 * kNumModelPoints || outs[1].total() != 1) {
    throw ModelFileError("pose landmark outputs have unexpected sizes (" +
                         std::to_string(outs[0].total()) +
                         "): rebuild the models with tools/pose/fetch_models");
  }
  const float* r = outs[0].ptr<float>();
  LandmarkNetOutput out;
  const double scale = roi.side_px / kInputSize;
  for (int k = 0; k < kNumModelPoints; ++k) {
    Landmark& l = out.points[k];
    const float* p = r + 5 * k;
    l.uv_px = cropToImage(roi, kInputSize, Eigen::Vector2d(p[0], p[1]));
    l.z = p[2] * scale;
    l.visibility = sigmoid(p[3]);
    l.presence = sigmoid(p[4]);
  }
  const double flag = outs[1].ptr<float>()[0];
  out.pose_presence = std::isfinite(flag) ? flag : 0.0;
  return out;
}

}  // namespace ppsbed::core::keypoints
