#pragma once
// Rotated square regions of interest (ROI) of BlazePose and the crops they define.
//
// A ROI is a square of side `side_px` centred at `centre_px` (image pixels, continuous
// coordinates: the top-left pixel spans [0, 1]²), rotated by `rotation` (rad): the crop's
// "up" (−v) maps to the image direction (sin r, −cos r), so r = 0 is an upright person and
// r > 0 turns the crop clockwise on screen. A crop of N × N pixels maps crop point q
// (continuous, [0, N]²) to the image point
//   p = centre + R(r) · (q · side/N − side/2),   R(r) = [cos r, −sin r; sin r, cos r].
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace ppsbed::core::keypoints {

struct Roi {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double side_px = 0.0;
  double rotation = 0.0;  // rad
};

// The ROI BlazePose derives from two points: `centre` (hip centre, or landmark 33) and
// `scale_point` (the point giving the body's scale and rotation, or landmark 34):
//   centre = centre, side = 2 · |scale_point − centre| · 1.25,
//   rotation = π/2 − atan2(−(s.y − c.y), s.x − c.x), wrapped to (−π, π].
Roi roiFromAlignmentPoints(const Eigen::Vector2d& centre, const Eigen::Vector2d& scale_point);

// The square ROI, unrotated, that holds the whole image (the detector's letterbox).
Roi letterboxRoi(int width, int height);

// 2 × 3 affine matrix (CV_64F) mapping crop pixels to image pixels, in OpenCV's
// pixel-index convention on both sides (pixel centres at integers), for cv::warpAffine with
// WARP_INVERSE_MAP.
cv::Mat cropToImageAffine(const Roi& roi, int crop_size);

// Maps a crop point (continuous coordinates, as the networks output them) to continuous
// image coordinates (subtract 0.5 for the pixel-index convention).
Eigen::Vector2d cropToImage(const Roi& roi, int crop_size, const Eigen::Vector2d& q);

// Samples the ROI of `image` into a crop_size × crop_size image (bilinear); pixels outside
// the image take `border` (cv::BORDER_CONSTANT with black, or cv::BORDER_REPLICATE).
cv::Mat cropRoi(const cv::Mat& image, const Roi& roi, int crop_size, int border);

}  // namespace ppsbed::core::keypoints
