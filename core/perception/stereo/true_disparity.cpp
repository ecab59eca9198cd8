#include "core/perception/stereo/true_disparity.hpp"

#include <cmath>

#include "core/perception/stereo/disparity.hpp"

namespace ppsbed::core::stereo {
namespace {

// Depth at a sub-pixel location of the original image (see the header); 0 if none.
float sampleDepth(const cv::Mat& depth, double u, double v) {
  const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= depth.cols || y0 + 1 >= depth.rows) {
    const int xn = static_cast<int>(std::lround(u)), yn = static_cast<int>(std::lround(v));
    if (xn < 0 || yn < 0 || xn >= depth.cols || yn >= depth.rows) return 0.0f;
    return depth.at<float>(yn, xn);
  }
  const float z00 = depth.at<float>(y0, x0), z01 = depth.at<float>(y0, x0 + 1);
  const float z10 = depth.at<float>(y0 + 1, x0), z11 = depth.at<float>(y0 + 1, x0 + 1);
  const float lo = std::min(std::min(z00, z01), std::min(z10, z11));
  const float hi = std::max(std::max(z00, z01), std::max(z10, z11));
  if (lo > 0.0f && hi <= lo * 1.02f) {
    const double a = u - x0, b = v - y0;
    return static_cast<float>((1 - a) * (1 - b) * z00 + a * (1 - b) * z01 + (1 - a) * b * z10 +
                              a * b * z11);
  }
  const int xn = static_cast<int>(std::lround(u)), yn = static_cast<int>(std::lround(v));
  return depth.at<float>(yn, xn);
}

}  // namespace

void trueDisparityFromDepth(const Rectifier& rectifier, const cv::Mat& depth_left,
                            cv::Mat& true_disparity) {
  if (!rectifier.valid())
    throw std::logic_error("stereo: trueDisparityFromDepth needs a valid rectification");
  const CameraIntrinsics& k = rectifier.intrinsics();
  checkImageMatches(k, depth_left, "depth");
  if (depth_left.type() != CV_32FC1)
    throw StereoInputError("stereo: depth image must be CV_32FC1 (m)");
  const double f = rectifier.focalRect();
  const Eigen::Vector2d c = rectifier.principalRect();
  const Eigen::Matrix3d R_ClrCl = rectifier.R1();
  const Eigen::Matrix3d R_ClClr = R_ClrCl.transpose();
  const double fb = f * rectifier.baseline();
  true_disparity.create(depth_left.size(), CV_32FC1);
  for (int y = 0; y < true_disparity.rows; ++y) {
    float* out = true_disparity.ptr<float>(y);
    for (int x = 0; x < true_disparity.cols; ++x) {
      const Eigen::Vector3d ray_Clr((x - c.x()) / f, (y - c.y()) / f, 1.0);
      const Eigen::Vector3d ray_Cl = R_ClClr * ray_Clr;
      out[x] = kInvalidDisparity;
      if (ray_Cl.z() <= 0.0) continue;
      const double u = k.fx * ray_Cl.x() / ray_Cl.z() + k.cx;
      const double v = k.fy * ray_Cl.y() / ray_Cl.z() + k.cy;
      const float z = sampleDepth(depth_left, u, v);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const double z_rect = z / ray_Cl.z();  // the point is z_rect · ray_Clr
      out[x] = static_cast<float>(fb / z_rect);
    }
  }
}

}  // namespace ppsbed::core::stereo
