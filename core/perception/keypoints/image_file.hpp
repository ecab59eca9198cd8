#pragma once
// Reads an image file as 8-bit BGR for the keypoint backends.
#include <opencv2/core.hpp>
#include <string>

namespace ppsbed::core::keypoints {

// Throws std::invalid_argument naming the file when it is missing, unreadable, not an image
// OpenCV decodes, or decodes to an empty image.
cv::Mat readImageBgr(const std::string& path);

}  // namespace ppsbed::core::keypoints
