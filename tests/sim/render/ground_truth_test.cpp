#include "sim/render/ground_truth.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace ppsbed::sim::render {
namespace {

// Depth image (along +z of C) of the plane z_F = z_plane seen by a camera at X_FC.
cv::Mat planeDepth(const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_FC, double z_plane) {
  cv::Mat d(k.height, k.width, CV_32FC1, cv::Scalar(0));
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray_C((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const Eigen::Vector3d ray_F = X_FC.linear() * ray_C;
      const double t = (z_plane - X_FC.translation().z()) / ray_F.z();
      if (t > 0) d.at<float>(v, u) = static_cast<float>(t);  // ray_C.z = 1: depth = t
    }
  }
  return d;
}

// Cameras looking along +z of F (x right, y down), at x = ∓b/2, each turned by ±vergence/2
// about its y axis towards the other.
Eigen::Isometry3d eye(double x, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, 0, 0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X;
}

TEST(GroundTruth, ParallelPairGivesFocalTimesBaselineOverDepth) {
  const core::CameraIntrinsics k;
  const double b = 0.068, z = 1.5;
  const Eigen::Isometry3d Xl = eye(-b / 2, 0), Xr = eye(b / 2, 0);
  const Rectification rect = rectifyPair(k, Xl, Xr);
  const TrueDisparity gt = trueDisparity(planeDepth(k, Xl, z), cv::Mat(), k, Xl, Xr, rect);
  EXPECT_GT(cv::countNonZero(gt.valid), k.width * k.height * 9 / 10);
  double max_err = 0, max_v = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      if (!gt.valid.at<std::uint8_t>(v, u)) continue;
      max_err = std::max(max_err, std::abs(gt.disparity.at<float>(v, u) - k.fx * b / z));
      max_v = std::max(max_v, std::abs(static_cast<double>(gt.v_error.at<float>(v, u))));
    }
  }
  EXPECT_LT(max_err, 1e-3);
  EXPECT_LT(max_v, 1e-3);
  EXPECT_EQ(cv::countNonZero(gt.occluded), 0);  // no right depth given
}

TEST(GroundTruth, VergedPairMatchesOpenCvRectifiedPoints) {
  const core::CameraIntrinsics k;
  const double b = 0.068, half_vergence = 0.09;
  const Eigen::Isometry3d Xl = eye(-b / 2, half_vergence), Xr = eye(b / 2, -half_vergence);
  const double z_plane = 0.8;
  const cv::Mat depth_l = planeDepth(k, Xl, z_plane);
  const cv::Mat depth_r = planeDepth(k, Xr, z_plane);
  const Rectification rect = rectifyPair(k, Xl, Xr);
  const TrueDisparity gt = trueDisparity(depth_l, depth_r, k, Xl, Xr, rect);
  // Reference: OpenCV's own rectification maps and point rectification.
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat D = cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat map_x, map_y;
  cv::initUndistortRectifyMap(K, D, rect.R1, rect.P1, rect.size, CV_32FC1, map_x, map_y);
  int checked = 0;
  for (int v1 = 20; v1 < k.height; v1 += 37) {
    for (int u1 = 20; u1 < k.width; u1 += 41) {
      if (!gt.valid.at<std::uint8_t>(v1, u1)) continue;
      // Rectified-left pixel → original left pixel → ray → point on the plane (in F).
      const double us = map_x.at<float>(v1, u1), vs = map_y.at<float>(v1, u1);
      const Eigen::Vector3d ray_F =
          Xl.linear() * Eigen::Vector3d((us - k.cx) / k.fx, (vs - k.cy) / k.fy, 1);
      const Eigen::Vector3d P_F =
          Xl.translation() + ray_F * ((z_plane - Xl.translation().z()) / ray_F.z());
      const Eigen::Vector3d p_Cr = Xr.inverse() * P_F;
      const std::vector<cv::Point2d> right = {
          {k.fx * p_Cr.x() / p_Cr.z() + k.cx, k.fy * p_Cr.y() / p_Cr.z() + k.cy}};
      std::vector<cv::Point2d> right_rect;
      cv::undistortPoints(right, right_rect, K, D, rect.R2, rect.P2);
      EXPECT_NEAR(gt.disparity.at<float>(v1, u1), u1 - right_rect[0].x, 0.02) << u1 << "," << v1;
      EXPECT_NEAR(right_rect[0].y, v1, 0.02);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
  // Converged eyes: disparity near the fixation distance is small, never NaN.
  EXPECT_EQ(cv::countNonZero(gt.disparity != gt.disparity), 0);
  // The plane is seen by both eyes; nothing occludes it, except points outside the right view.
  EXPECT_LT(cv::countNonZero(gt.occluded), cv::countNonZero(gt.valid) / 3);
}

TEST(GroundTruth, OcclusionAndWrongRectificationAreReported) {
  const core::CameraIntrinsics k;
  const double b = 0.068;
  const Eigen::Isometry3d Xl = eye(-b / 2, 0), Xr = eye(b / 2, 0);
  const cv::Mat depth_l = planeDepth(k, Xl, 2.0);
  // Something at 0.3 m covers the whole right view.
  const cv::Mat occluder(k.height, k.width, CV_32FC1, cv::Scalar(0.3));
  const TrueDisparity hidden = trueDisparity(depth_l, occluder, k, Xl, Xr, rectifyPair(k, Xl, Xr));
  EXPECT_EQ(cv::countNonZero(hidden.occluded), cv::countNonZero(hidden.valid));
  // A rectification computed for a slightly pitched right eye leaves vertical disparity.
  Eigen::Isometry3d Xr_wrong = Xr;
  Xr_wrong.rotate(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
  const TrueDisparity wrong =
      trueDisparity(depth_l, cv::Mat(), k, Xl, Xr, rectifyPair(k, Xl, Xr_wrong));
  EXPECT_GT(std::abs(wrong.v_error.at<float>(k.height / 2, k.width / 2)), 1.0);
}

TEST(GroundTruth, PointsProjectWithVisibility) {
  const core::CameraIntrinsics k;
  const Eigen::Isometry3d X_FC = eye(0, 0);
  cv::Mat depth(k.height, k.width, CV_32FC1, cv::Scalar(0));
  depth(cv::Rect(0, 0, 100, 240)).setTo(0.5);  // a near wall over the image's left part
  const std::vector<Eigen::Vector3d> p = {
      {0.2, 0.1, 2.0},    // visible (nothing drawn there)
      {-0.9, 0.0, 2.0},   // behind the near wall: occluded
      {-0.2, 0.0, 0.55},  // just behind the wall surface, within the tolerance: visible
      {0.0, 0.0, -1.0},   // behind the camera
      {3.0, 0.0, 1.0},    // outside the image
  };
  const auto r = projectPoints(p, X_FC, k, depth);
  EXPECT_NEAR(r[0].uv_px.x(), 257.34 * 0.1 + 160, 1e-9);
  EXPECT_NEAR(r[0].uv_px.y(), 257.34 * 0.05 + 120, 1e-9);
  EXPECT_TRUE(r[0].visible);
  EXPECT_TRUE(r[1].in_image);
  EXPECT_FALSE(r[1].visible);
  EXPECT_TRUE(r[2].visible);
  EXPECT_FALSE(r[3].in_front);
  EXPECT_FALSE(r[3].visible);
  EXPECT_TRUE(r[4].in_front);
  EXPECT_FALSE(r[4].in_image);
  // The keypoint message carries the same.
  std::vector<Eigen::Vector3d> thirteen(core::kNumKeypoints, Eigen::Vector3d(0.2, 0.1, 2.0));
  thirteen[1] = p[1];
  const core::Keypoints2D kp = trueKeypoints2D(thirteen, X_FC, k, depth, 1.25);
  EXPECT_EQ(kp.t, 1.25);
  EXPECT_TRUE(kp.points[0].valid);
  EXPECT_EQ(kp.points[0].confidence, 1.0);
  EXPECT_FALSE(kp.points[1].valid);
  EXPECT_THROW(trueKeypoints2D(p, X_FC, k, depth, 0.0), std::invalid_argument);
  EXPECT_THROW(projectPoints(p, X_FC, k, cv::Mat(10, 10, CV_32FC1)), std::invalid_argument);
}

}  // namespace
}  // namespace ppsbed::sim::render
