#include "core/perception/keypoints/image_file.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace ppsbed::core::keypoints {

cv::Mat readImageBgr(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::invalid_argument(path + ": no such image file");
  }
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(path + ": cannot read the image (" + e.err + ")");
  }
  if (img.empty()) {
    throw std::invalid_argument(path +
                                ": cannot read the image (empty, truncated or not an "
                                "image format OpenCV decodes)");
  }
  return img;
}

}  // namespace ppsbed::core::keypoints
