#include "sim/render/ground_truth.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <string>

#include "sim/render/camera.hpp"

namespace ppsbed::sim::render {
namespace {

cv::Matx33d cameraMatrix(const core::CameraIntrinsics& k) {
  return {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
}

Eigen::Matrix3d toEigen(const cv::Matx33d& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e(r, c) = m(r, c);
  }
  return e;
}

// Depth at a fractional pixel: bilinear if the four neighbours are on one surface (within
// 2 % of each other and all non-zero), else the nearest pixel. 0 outside or on nothing.
float sampleDepth(const cv::Mat& d, double u, double v) {
  const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
  if (iu < 0 || iv < 0 || iu >= d.cols || iv >= d.rows) return 0.0f;
  const float nearest = d.at<float>(iv, iu);
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= d.cols || v0 + 1 >= d.rows) return nearest;
  const float a = d.at<float>(v0, u0), b = d.at<float>(v0, u0 + 1), c = d.at<float>(v0 + 1, u0),
              e = d.at<float>(v0 + 1, u0 + 1);
  const float lo = std::min({a, b, c, e}), hi = std::max({a, b, c, e});
  if (lo <= 0.0f || hi > lo * 1.02f) return nearest;
  const double tu = u - u0, tv = v - v0;
  return static_cast<float>((1 - tv) * ((1 - tu) * a + tu * b) + tv * ((1 - tu) * c + tu * e));
}

void checkDepth(const cv::Mat& d, const core::CameraIntrinsics& k, const char* name) {
  if (d.type() != CV_32FC1 || d.cols != k.width || d.rows != k.height) {
    throw std::invalid_argument(std::string(name) + ": expected CV_32FC1 " +
                                std::to_string(k.width) + "x" + std::to_string(k.height));
  }
}

}  // namespace

void stereoExtrinsics(const Eigen::Isometry3d& X_FCl, const Eigen::Isometry3d& X_FCr,
                      cv::Matx33d& R, cv::Vec3d& T) {
  const Eigen::Isometry3d X_CrCl = X_FCr.inverse() * X_FCl;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = X_CrCl.linear()(r, c);
    T[r] = X_CrCl.translation()[r];
  }
}

Rectification rectifyPair(const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_FCl,
                          const Eigen::Isometry3d& X_FCr) {
  checkIntrinsics(k);
  cv::Matx33d R;
  cv::Vec3d T;
  stereoExtrinsics(X_FCl, X_FCr, R, T);
  const cv::Matx33d K = cameraMatrix(k);
  const cv::Mat D = cv::Mat::zeros(1, 5, CV_64F);
  Rectification out;
  out.size = cv::Size(k.width, k.height);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, D, K, D, out.size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0,
                    out.size);
  out.R1 = cv::Matx33d(R1);
  out.R2 = cv::Matx33d(R2);
  out.P1 = cv::Matx34d(P1);
  out.P2 = cv::Matx34d(P2);
  return out;
}

TrueDisparity trueDisparity(const cv::Mat& depth_left, const cv::Mat& depth_right,
                            const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_FCl,
                            const Eigen::Isometry3d& X_FCr, const Rectification& rect,
                            double occlusion_tol_m) {
  checkIntrinsics(k);
  checkDepth(depth_left, k, "trueDisparity: depth_left");
  const bool have_right = !depth_right.empty();
  if (have_right) checkDepth(depth_right, k, "trueDisparity: depth_right");
  if (rect.size.width <= 0 || rect.size.height <= 0) {
    throw std::invalid_argument("trueDisparity: rectification size must be positive");
  }
  const Eigen::Matrix3d R1 = toEigen(rect.R1), R2 = toEigen(rect.R2);
  Eigen::Matrix3d Kr1, Kr2;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      Kr1(r, c) = rect.P1(r, c);
      Kr2(r, c) = rect.P2(r, c);
    }
  }
  const Eigen::Matrix3d K = toEigen(cameraMatrix(k));
  // Rectified-left pixel → ray in the left camera: R1ᵀ K_r1⁻¹ [u v 1].
  const Eigen::Matrix3d ray_from_rect = R1.transpose() * Kr1.inverse();
  const Eigen::Isometry3d X_CrCl = X_FCr.inverse() * X_FCl;

  TrueDisparity out;
  out.disparity = cv::Mat::zeros(rect.size, CV_32FC1);
  out.valid = cv::Mat::zeros(rect.size, CV_8UC1);
  out.occluded = cv::Mat::zeros(rect.size, CV_8UC1);
  out.v_error = cv::Mat::zeros(rect.size, CV_32FC1);
  for (int v1 = 0; v1 < rect.size.height; ++v1) {
    for (int u1 = 0; u1 < rect.size.width; ++u1) {
      const Eigen::Vector3d ray = ray_from_rect * Eigen::Vector3d(u1, v1, 1.0);
      if (ray.z() <= 0) continue;
      const Eigen::Vector3d pix = K * (ray / ray.z());
      const float z = sampleDepth(depth_left, pix.x(), pix.y());
      if (z <= 0.0f) continue;
      const Eigen::Vector3d p_Cl = ray / ray.z() * static_cast<double>(z);
      const Eigen::Vector3d q1 = Kr1 * (R1 * p_Cl);
      const Eigen::Vector3d p_Cr = X_CrCl * p_Cl;
      const Eigen::Vector3d q2 = Kr2 * (R2 * p_Cr);
      if (q1.z() <= 0 || q2.z() <= 0) continue;
      const double ul = q1.x() / q1.z(), vl = q1.y() / q1.z();
      const double ur = q2.x() / q2.z(), vr = q2.y() / q2.z();
      out.disparity.at<float>(v1, u1) = static_cast<float>(ul - ur);
      out.v_error.at<float>(v1, u1) = static_cast<float>(vr - vl);
      out.valid.at<std::uint8_t>(v1, u1) = 255;
      if (have_right) {
        const Eigen::Vector2d uv_r = projectPixel(k, p_Cr);
        const int iu = static_cast<int>(std::lround(uv_r.x())),
                  iv = static_cast<int>(std::lround(uv_r.y()));
        bool hidden = p_Cr.z() <= 0 || iu < 0 || iv < 0 || iu >= k.width || iv >= k.height;
        if (!hidden) {
          const float zr = depth_right.at<float>(iv, iu);
          hidden = zr > 0.0f && zr < p_Cr.z() - occlusion_tol_m;
        }
        if (hidden) out.occluded.at<std::uint8_t>(v1, u1) = 255;
      }
    }
  }
  return out;
}

std::vector<ProjectedPoint> projectPoints(std::span<const Eigen::Vector3d> p_F,
                                          const Eigen::Isometry3d& X_FC,
                                          const core::CameraIntrinsics& k, const cv::Mat& depth,
                                          double occlusion_tol_m) {
  checkIntrinsics(k);
  if (!depth.empty()) checkDepth(depth, k, "projectPoints: depth");
  const Eigen::Isometry3d X_CF = X_FC.inverse();
  std::vector<ProjectedPoint> out(p_F.size());
  for (std::size_t i = 0; i < p_F.size(); ++i) {
    ProjectedPoint& o = out[i];
    const Eigen::Vector3d p_C = X_CF * p_F[i];
    o.z = p_C.z();
    o.in_front = p_C.z() > 0;
    if (!o.in_front) continue;
    o.uv_px = projectPixel(k, p_C);
    o.in_image = o.uv_px.x() >= -0.5 && o.uv_px.x() < k.width - 0.5 && o.uv_px.y() >= -0.5 &&
                 o.uv_px.y() < k.height - 0.5;
    if (!o.in_image) continue;
    o.visible = true;
    if (!depth.empty()) {
      const int iu = std::clamp(static_cast<int>(std::lround(o.uv_px.x())), 0, k.width - 1);
      const int iv = std::clamp(static_cast<int>(std::lround(o.uv_px.y())), 0, k.height - 1);
      const float d = depth.at<float>(iv, iu);
      if (d > 0.0f && d < o.z - occlusion_tol_m) o.visible = false;
    }
  }
  return out;
}

core::Keypoints2D trueKeypoints2D(std::span<const Eigen::Vector3d> p_F,
                                  const Eigen::Isometry3d& X_FC, const core::CameraIntrinsics& k,
                                  const cv::Mat& depth, double t, double occlusion_tol_m) {
  if (p_F.size() != static_cast<std::size_t>(core::kNumKeypoints)) {
    throw std::invalid_argument("trueKeypoints2D: expected " + std::to_string(core::kNumKeypoints) +
                                " keypoints, got " + std::to_string(p_F.size()));
  }
  const auto projected = projectPoints(p_F, X_FC, k, depth, occlusion_tol_m);
  core::Keypoints2D out;
  out.t = t;
  for (int i = 0; i < core::kNumKeypoints; ++i) {
    const ProjectedPoint& p = projected[static_cast<std::size_t>(i)];
    auto& kp = out.points[static_cast<std::size_t>(i)];
    kp.uv_px = p.uv_px;
    kp.valid = p.visible;
    kp.confidence = p.visible ? 1.0 : 0.0;
  }
  return out;
}

}  // namespace ppsbed::sim::render
