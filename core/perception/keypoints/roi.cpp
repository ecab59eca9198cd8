#include "core/perception/keypoints/roi.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace ppsbed::core::keypoints {

Roi roiFromAlignmentPoints(const Eigen::Vector2d& centre, const Eigen::Vector2d& scale_point) {
  const Eigen::Vector2d d = scale_point - centre;
  Roi roi;
  roi.centre_px = centre;
  roi.side_px = 2.0 * d.norm() * 1.25;
  double r = std::numbers::pi / 2 - std::atan2(-d.y(), d.x());
  r = r - 2 * std::numbers::pi * std::floor((r + std::numbers::pi) / (2 * std::numbers::pi));
  roi.rotation = r;
  return roi;
}

Roi letterboxRoi(int width, int height) {
  Roi roi;
  roi.centre_px = Eigen::Vector2d(width / 2.0, height / 2.0);
  roi.side_px = std::max(width, height);
  return roi;
}

cv::Mat cropToImageAffine(const Roi& roi, int crop_size) {
  // Continuous coordinates are pixel-index coordinates + 0.5 on both sides.
  const double s = roi.side_px / crop_size;
  const double c = std::cos(roi.rotation), sn = std::sin(roi.rotation);
  // p_cont = centre + R (s (i + 0.5) − side/2);  p_index = p_cont − 0.5
  const Eigen::Vector2d k(0.5 * s - roi.side_px / 2, 0.5 * s - roi.side_px / 2);
  const Eigen::Vector2d offset = roi.centre_px +
                                 Eigen::Vector2d(c * k.x() - sn * k.y(), sn * k.x() + c * k.y()) -
                                 Eigen::Vector2d(0.5, 0.5);
  cv::Mat m = (cv::Mat_<double>(2, 3) << c * s, -sn * s, offset.x(), sn * s, c * s, offset.y());
  return m;
}

Eigen::Vector2d cropToImage(const Roi& roi, int crop_size, const Eigen::Vector2d& q) {
  const double s = roi.side_px / crop_size;
  const double c = std::cos(roi.rotation), sn = std::sin(roi.rotation);
  const Eigen::Vector2d k = q * s - Eigen::Vector2d::Constant(roi.side_px / 2);
  return roi.centre_px + Eigen::Vector2d(c * k.x() - sn * k.y(), sn * k.x() + c * k.y());
}

cv::Mat cropRoi(const cv::Mat& image, const Roi& roi, int crop_size, int border) {
  cv::Mat crop;
  cv::warpAffine(image, crop, cropToImageAffine(roi, crop_size), cv::Size(crop_size, crop_size),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, border, cv::Scalar::all(0));
  return crop;
}

}  // namespace ppsbed::core::keypoints
