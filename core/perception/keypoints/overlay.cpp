#include "core/perception/keypoints/overlay.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ppsbed::core::keypoints {

namespace {
cv::Point2f toCv(const Eigen::Vector2d& p) { return {float(p.x()), float(p.y())}; }
}  // namespace

cv::Mat drawKeypoints(const cv::Mat& bgr, const KeypointsOutput& result) {
  cv::Mat img = bgr.clone();
  const int thick = std::max(1, std::min(img.cols, img.rows) / 240);
  const double font = 0.3 * thick;
  if (result.roi.side_px > 0) {
    const double c = std::cos(result.roi.rotation), s = std::sin(result.roi.rotation);
    const double h = result.roi.side_px / 2;
    std::vector<cv::Point> corners;
    for (const auto& [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) {
      const Eigen::Vector2d p = result.roi.centre_px +
                                Eigen::Vector2d(c * x - s * y, s * x + c * y) -
                                Eigen::Vector2d(0.5, 0.5);
      corners.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
    }
    cv::polylines(img, corners, true, cv::Scalar(255, 128, 0), thick, cv::LINE_AA);
  }
  if (result.landmarks) {
    for (const auto& [a, b] : kSkeletonEdges) {
      cv::line(img, toCv((*result.landmarks)[a].uv_px), toCv((*result.landmarks)[b].uv_px),
               cv::Scalar(200, 200, 200), thick, cv::LINE_AA);
    }
  }
  for (int k = 0; k < kNumKeypoints; ++k) {
    const Keypoint2D& p = result.keypoints.points[k];
    if (!p.valid && !result.landmarks) continue;
    const cv::Scalar colour = p.valid ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 230);
    cv::circle(img, toCv(p.uv_px), 2 * thick + 1, colour, cv::FILLED, cv::LINE_AA);
    cv::putText(img, std::string(kKeypointNames[k]), toCv(p.uv_px) + cv::Point2f(4, -4),
                cv::FONT_HERSHEY_SIMPLEX, font, colour, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace ppsbed::core::keypoints
