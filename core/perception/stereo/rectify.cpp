#include "core/perception/stereo/rectify.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace ppsbed::core::stereo {
namespace {

bool finiteIsometry(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

bool orthonormal(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

Eigen::Matrix3d fromCv3(const cv::Mat& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m.at<double>(r, c);
  return out;
}

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& uv) {
  const Eigen::Vector3d h = H * Eigen::Vector3d(uv.x(), uv.y(), 1.0);
  return h.head<2>() / h.z();
}

}  // namespace

const char* rectifyStatusName(RectifyStatus s) {
  switch (s) {
    case RectifyStatus::kOk:
      return "ok";
    case RectifyStatus::kDegenerate:
      return "degenerate eye poses";
  }
  return "?";
}

void checkIntrinsics(const CameraIntrinsics& k) {
  const bool finite =
      std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) && std::isfinite(k.cy);
  if (k.width <= 0 || k.height <= 0 || !finite || k.fx <= 0.0 || k.fy <= 0.0) {
    std::ostringstream msg;
    msg << "stereo: camera intrinsics must be finite with positive size and focal lengths, got "
        << "width " << k.width << ", height " << k.height << ", fx " << k.fx << ", fy " << k.fy
        << ", cx " << k.cx << ", cy " << k.cy;
    throw StereoInputError(msg.str());
  }
}

void checkImageMatches(const CameraIntrinsics& k, const cv::Mat& image, const char* what) {
  if (image.empty()) {
    throw StereoInputError(std::string("stereo: ") + what + " image is empty, expected " +
                           std::to_string(k.width) + " x " + std::to_string(k.height));
  }
  if (image.cols != k.width || image.rows != k.height) {
    std::ostringstream msg;
    msg << "stereo: " << what << " image is " << image.cols << " x " << image.rows
        << " but the intrinsics are for " << k.width << " x " << k.height;
    throw StereoInputError(msg.str());
  }
}

Rectifier::Rectifier(RectifyParams params) : params_(params) {}

bool Rectifier::poseUnchanged(const Eigen::Isometry3d& X_ClCr, const CameraIntrinsics& k) const {
  if (!valid_) return false;
  if (k.width != intrinsics_.width || k.height != intrinsics_.height || k.fx != intrinsics_.fx ||
      k.fy != intrinsics_.fy || k.cx != intrinsics_.cx || k.cy != intrinsics_.cy)
    return false;
  const Eigen::AngleAxisd dR(X_ClCr_.linear().transpose() * X_ClCr.linear());
  const double dp = (X_ClCr_.translation() - X_ClCr.translation()).norm();
  return std::abs(dR.angle()) <= params_.recompute_tol_rad && dp <= params_.recompute_tol_m;
}

RectifyStatus Rectifier::update(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_RCl,
                                const Eigen::Isometry3d& X_RCr) {
  checkIntrinsics(intrinsics);
  if (!finiteIsometry(X_RCl) || !finiteIsometry(X_RCr) || !orthonormal(X_RCl.linear()) ||
      !orthonormal(X_RCr.linear())) {
    valid_ = false;
    return RectifyStatus::kDegenerate;
  }
  const Eigen::Isometry3d X_ClCr = X_RCl.inverse() * X_RCr;
  const Eigen::Vector3d p_ClCr = X_ClCr.translation();
  const double b = p_ClCr.norm();
  const double rel_angle = Eigen::AngleAxisd(X_ClCr.linear()).angle();
  if (!(b >= params_.min_baseline_m) || std::abs(rel_angle) > params_.max_relative_rotation_rad ||
      std::acos(std::clamp(p_ClCr.x() / b, -1.0, 1.0)) > params_.max_baseline_angle_rad) {
    valid_ = false;
    return RectifyStatus::kDegenerate;
  }
  if (!poseUnchanged(X_ClCr, intrinsics)) {
    intrinsics_ = intrinsics;
    if (recompute(X_ClCr) != RectifyStatus::kOk) {
      valid_ = false;
      return RectifyStatus::kDegenerate;
    }
  }
  X_RClr_ = X_RCl;
  X_RClr_.linear() = X_RCl.linear() * R1_.transpose();
  valid_ = true;
  return RectifyStatus::kOk;
}

RectifyStatus Rectifier::recompute(const Eigen::Isometry3d& X_ClCr) {
  const CameraIntrinsics& k = intrinsics_;
  const cv::Matx33d K(k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  const cv::Mat no_distortion;
  // OpenCV wants the transform from camera 1 to camera 2: x_Cr = R · x_Cl + T.
  const Eigen::Isometry3d X_CrCl = X_ClCr.inverse();
  const cv::Matx33d R = toCv(X_CrCl.linear());
  const cv::Vec3d T(X_CrCl.translation().x(), X_CrCl.translation().y(), X_CrCl.translation().z());
  const cv::Size size(k.width, k.height);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, no_distortion, K, no_distortion, size, R, T, R1, R2, P1, P2, Q,
                    cv::CALIB_ZERO_DISPARITY, params_.alpha, size);
  if (!cv::checkRange(R1) || !cv::checkRange(R2) || !cv::checkRange(P1) || !cv::checkRange(P2) ||
      !cv::checkRange(Q))
    return RectifyStatus::kDegenerate;
  // Horizontal stereo only: the right camera must be offset along x' (P2(1,3) = 0).
  const double f = P1.at<double>(0, 0);
  const double Tx_f = P2.at<double>(0, 3);
  if (!(f > 0.0) || !(Tx_f < 0.0) || std::abs(P2.at<double>(1, 3)) > 1e-9 * std::abs(Tx_f))
    return RectifyStatus::kDegenerate;

  R1_ = fromCv3(R1);
  R2_ = fromCv3(R2);
  f_rect_ = f;
  cx_rect_ = P1.at<double>(0, 2);
  cy_rect_ = P1.at<double>(1, 2);
  baseline_ = -Tx_f / f;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) Q_(r, c) = Q.at<double>(r, c);
  Eigen::Matrix3d K_e;
  K_e << k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0;
  Eigen::Matrix3d Kp1 = fromCv3(P1.colRange(0, 3));
  Eigen::Matrix3d Kp2 = fromCv3(P2.colRange(0, 3));
  H1_ = Kp1 * R1_ * K_e.inverse();
  H2_ = Kp2 * R2_ * K_e.inverse();

  cv::initUndistortRectifyMap(K, no_distortion, R1, P1, size, CV_32FC1, map_lx_, map_ly_);
  cv::convertMaps(map_lx_, map_ly_, map_l1_, map_l2_, CV_16SC2);
  cv::Mat map_rx, map_ry;
  cv::initUndistortRectifyMap(K, no_distortion, R2, P2, size, CV_32FC1, map_rx, map_ry);
  cv::convertMaps(map_rx, map_ry, map_r1_, map_r2_, CV_16SC2);
  X_ClCr_ = X_ClCr;
  ++recompute_count_;
  return RectifyStatus::kOk;
}

void Rectifier::remap(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rect,
                      cv::Mat& right_rect) const {
  if (!valid_)
    throw std::logic_error("stereo: Rectifier::remap called without a valid rectification");
  checkImageMatches(intrinsics_, left, "left");
  checkImageMatches(intrinsics_, right, "right");
  cv::remap(left, left_rect, map_l1_, map_l2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right, right_rect, map_r1_, map_r2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

void Rectifier::remapLeft(const cv::Mat& left, cv::Mat& left_rect, bool nearest) const {
  if (!valid_)
    throw std::logic_error("stereo: Rectifier::remapLeft called without a valid rectification");
  checkImageMatches(intrinsics_, left, "left");
  if (nearest)
    cv::remap(left, left_rect, map_lx_, map_ly_, cv::INTER_NEAREST, cv::BORDER_CONSTANT);
  else
    cv::remap(left, left_rect, map_l1_, map_l2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

Eigen::Vector2d Rectifier::rectifyLeftPixel(const Eigen::Vector2d& uv_px) const {
  return applyHomography(H1_, uv_px);
}
Eigen::Vector2d Rectifier::rectifyRightPixel(const Eigen::Vector2d& uv_px) const {
  return applyHomography(H2_, uv_px);
}

Eigen::Vector3d Rectifier::reprojectToRectified(double u, double v, double d) const {
  const Eigen::Vector4d h = Q_ * Eigen::Vector4d(u, v, d, 1.0);
  return h.head<3>() / h.w();
}

}  // namespace ppsbed::core::stereo
