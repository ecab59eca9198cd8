#include "core/perception/stereo/disparity.hpp"

#include <cmath>

#include "core/perception/stereo/rectify.hpp"

namespace ppsbed::core::stereo {

DisparityQuality evaluateDisparity(const cv::Mat& disparity, const cv::Mat& true_disparity,
                                   const cv::Mat& mask) {
  if (disparity.type() != CV_32FC1 || true_disparity.type() != CV_32FC1 ||
      disparity.size() != true_disparity.size() ||
      (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != disparity.size())))
    throw StereoInputError(
        "stereo: evaluateDisparity needs CV_32FC1 disparities of one size and a CV_8UC1 mask "
        "of that size (or none)");
  DisparityQuality q;
  long n = 0, estimated = 0, bad1 = 0, bad3 = 0;
  double sum = 0.0;
  for (int y = 0; y < disparity.rows; ++y) {
    const float* d = disparity.ptr<float>(y);
    const float* t = true_disparity.ptr<float>(y);
    const unsigned char* m = mask.empty() ? nullptr : mask.ptr<unsigned char>(y);
    for (int x = 0; x < disparity.cols; ++x) {
      if ((m && !m[x]) || !validDisparity(t[x])) continue;
      ++n;
      if (!validDisparity(d[x])) {
        ++bad1;
        ++bad3;
        continue;
      }
      const double e = std::abs(static_cast<double>(d[x]) - t[x]);
      ++estimated;
      sum += e;
      if (e > 1.0) ++bad1;
      if (e > 3.0) ++bad3;
    }
  }
  q.pixels = static_cast<int>(n);
  if (n == 0) return q;
  q.epe_px = estimated > 0 ? sum / estimated : 0.0;
  q.bad1_rate = static_cast<double>(bad1) / n;
  q.bad3_rate = static_cast<double>(bad3) / n;
  q.invalid_rate = static_cast<double>(n - estimated) / n;
  return q;
}

}  // namespace ppsbed::core::stereo
