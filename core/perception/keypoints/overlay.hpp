#pragma once
// Draws a keypoint result on a copy of the image: the BlazePose skeleton (thin grey lines,
// when the 33 landmarks are present), the ROI (blue), and the 13 keypoints (green when valid,
// red when not, each with its name).
#include <opencv2/core.hpp>

#include "core/perception/keypoints/estimator.hpp"

namespace ppsbed::core::keypoints {

cv::Mat drawKeypoints(const cv::Mat& bgr, const KeypointsOutput& result);

}  // namespace ppsbed::core::keypoints
