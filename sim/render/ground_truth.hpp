#pragma once
// Ground truth for perception tests, computed from the rendered metric depth and the true
// camera poses (no rendering here; plain OpenCV/Eigen).
//
// Stereo convention (OpenCV stereoRectify): camera 1 = left, camera 2 = right;
// p_Cr = R · p_Cl + T. The rectified left image is the left image warped by
// H1 = K_r1 · R1 · K⁻¹ (K_r1 = P1's left 3 × 3), the rectified right by H2 = K_r2 · R2 · K⁻¹.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "core/msg/messages.hpp"

namespace ppsbed::sim::render {

// What cv::stereoRectify returns (R1, R2 rotations; P1, P2 projections), for an image size.
struct Rectification {
  cv::Matx33d R1, R2;
  cv::Matx34d P1, P2;
  cv::Size size;
};

// R, T of the pair (p_Cr = R p_Cl + T) from the two camera poses in any common frame F.
void stereoExtrinsics(const Eigen::Isometry3d& X_FCl, const Eigen::Isometry3d& X_FCr,
                      cv::Matx33d& R, cv::Vec3d& T);

// cv::stereoRectify for two undistorted cameras with intrinsics k, zero disparity at
// infinity (CALIB_ZERO_DISPARITY), alpha = 0, same output size.
Rectification rectifyPair(const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_FCl,
                          const Eigen::Isometry3d& X_FCr);

struct TrueDisparity {
  cv::Mat disparity;  // CV_32F, rect.size: u_left − u_right (px) at each rectified-left pixel; 0
                      // where invalid
  cv::Mat valid;      // CV_8U: 255 where the left view sees geometry at that pixel
  cv::Mat occluded;   // CV_8U: 255 where the point is hidden in the right view or outside it
                      // (only if depth_right was given; else all 0)
  cv::Mat v_error;  // CV_32F: v_right − v_left (px), ≈ 0 if the rectification matches the poses
};

// For every rectified-left pixel (u1, v1): traces its ray back into the left image, takes
// the rendered depth there (bilinear on one surface, nearest across depth edges), forms the
// 3D point p_Cl and projects it into the rectified left (K_r1 R1 p_Cl) and right
// (K_r2 R2 p_Cr, p_Cr from the true poses) images; disparity = u1 − u2.
// depth_left/right: CV_32F metric depth along +z (0 = nothing), as rendered.
// occlusion_tol_m: a point counts as visible in the right view if the right depth at its
// pixel is not nearer than z_Cr − occlusion_tol_m.
// Throws std::invalid_argument for wrong types/sizes.
TrueDisparity trueDisparity(const cv::Mat& depth_left, const cv::Mat& depth_right,
                            const core::CameraIntrinsics& k, const Eigen::Isometry3d& X_FCl,
                            const Eigen::Isometry3d& X_FCr, const Rectification& rect,
                            double occlusion_tol_m = 0.01);

struct ProjectedPoint {
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();  // OpenCV pixel (u right, v down)
  double z = 0.0;                                   // m along the optical axis
  bool in_front = false;                            // z > 0
  bool in_image = false;  // in front and inside [−0.5, W − 0.5) × [−0.5, H − 0.5)
  bool visible = false;   // in image and not occluded according to `depth`
};

// Projects points given in frame F into the camera at X_FC. If `depth` (CV_32F, metric, the
// render of that camera) is non-empty, a point is occluded when the depth at its pixel is
// nearer than z − occlusion_tol_m. Joint centres lie inside the body, behind the skin the
// camera sees, so the default tolerance (0.12 m) is about the radius of a torso; 0 where the
// depth is 0 (nothing drawn) counts as not occluded.
std::vector<ProjectedPoint> projectPoints(std::span<const Eigen::Vector3d> p_F,
                                          const Eigen::Isometry3d& X_FC,
                                          const core::CameraIntrinsics& k, const cv::Mat& depth,
                                          double occlusion_tol_m = 0.12);

// The projection of the 13 true keypoints (p_F in keypoint order) as a Keypoints2D message:
// valid and confidence 1 where visible, else invalid with confidence 0.
core::Keypoints2D trueKeypoints2D(std::span<const Eigen::Vector3d> p_F,
                                  const Eigen::Isometry3d& X_FC, const core::CameraIntrinsics& k,
                                  const cv::Mat& depth, double t, double occlusion_tol_m = 0.12);

}  // namespace ppsbed::sim::render
