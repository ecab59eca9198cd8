#pragma once
// Stereo rectification of the iCub's verging eyes, recomputed from the eye poses.
//
// Inputs: the pinhole intrinsics K (shared by both eyes, no distortion) and the eye camera
// poses X_RCl, X_RCr in the root frame R (OpenCV camera convention: +z optical axis, +x image
// right, +y image down), as given by the head kinematics at the current encoder values.
//
// The rectification only depends on the relative pose X_ClCr, so it is recomputed
// (cv::stereoRectify with CALIB_ZERO_DISPARITY + cv::initUndistortRectifyMap) only when X_ClCr
// changes beyond a small tolerance (eye pan/tilt); a neck or torso motion only moves the
// rectified frame Cl' in R, which costs nothing.
//
// Frames: Cl' is the rectified left camera: R_ClCl' = R1ᵀ, same origin as Cl. In Cl' and Cr'
// the two image planes are coplanar, rows are epipolar lines, and a point at depth Z' (along
// +z of Cl') has disparity d = u_l − u_r = f' · b / Z' (px), b the baseline (m), f' the
// rectified focal length (px). Q (4 × 4) maps (u', v', d, 1) to homogeneous p_Cl'.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "core/input/input_error.hpp"
#include "core/msg/messages.hpp"

namespace ppsbed::core::stereo {

// Bad input to the stereo stage (images that do not match the intrinsics, invalid
// intrinsics): a programming or configuration error, thrown with the offending values.
class StereoInputError : public InputError {
 public:
  using InputError::InputError;
};

struct RectifyParams {
  // cv::stereoRectify's free scaling: −1 keeps the focal length (OpenCV's default scaling),
  // 0 zooms so that only valid pixels remain, 1 keeps every source pixel. 0.5, measured
  // against −1 and 1 (results/perception/README.md): −1 cuts about the left image's rightmost
  // 20 px, which the eyes' vergence rotates out of the rectified image, so a hand there gets
  // no depth (hand_vs_head's left hand: 28 % dropout with it wholly in view, 0 % at 0.5);
  // 1 also measures the network's misplaced keypoints of a body cut by the image's border
  // (static_reach's pooled p99 0.27 m, over issue 16's 0.25 m; 0.18 m at 0.5).
  double alpha = 0.5;
  // X_ClCr changes below these leave the cached rectification in place.
  double recompute_tol_rad = 1e-4;
  double recompute_tol_m = 1e-5;
  // Degeneracy limits: relative rotation of the eyes, angle between the baseline and the
  // left camera's x axis (beyond these the two views are no longer near-parallel), and the
  // smallest baseline.
  double max_relative_rotation_rad = 60.0 * 3.14159265358979323846 / 180.0;
  double max_baseline_angle_rad = 45.0 * 3.14159265358979323846 / 180.0;
  double min_baseline_m = 1e-3;
};

enum class RectifyStatus {
  kOk = 0,      // rectification valid (recomputed or cached)
  kDegenerate,  // eye poses unusable (NaN, baseline ~0, views far from parallel); no 3D
};
const char* rectifyStatusName(RectifyStatus s);

// Checks that `intrinsics` are finite and positive and that `image` (if not empty) has the
// size they state. Throws StereoInputError naming `what` and both sizes.
void checkIntrinsics(const CameraIntrinsics& intrinsics);
void checkImageMatches(const CameraIntrinsics& intrinsics, const cv::Mat& image, const char* what);

class Rectifier {
 public:
  explicit Rectifier(RectifyParams params = {});

  // Brings the rectification up to date with the intrinsics and eye poses. Throws
  // StereoInputError for invalid intrinsics; returns kDegenerate (and keeps valid() false
  // until a good pair comes) for unusable poses. Allocates only when it recomputes.
  RectifyStatus update(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_RCl,
                       const Eigen::Isometry3d& X_RCr);

  bool valid() const { return valid_; }
  // How many times the maps were (re)computed since construction (for tests and logs).
  int recomputeCount() const { return recompute_count_; }

  // Remaps both images (any type) into the rectified pair. Requires valid().
  void remap(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rect,
             cv::Mat& right_rect) const;
  // Remaps the left image only; `nearest` for label or depth images.
  void remapLeft(const cv::Mat& left, cv::Mat& left_rect, bool nearest) const;

  // An unrectified left pixel (u, v) → the rectified left pixel (u', v'): the homography
  // H = K' · R1 · K⁻¹ (what cv::undistortPoints(…, R1, P1) computes without distortion).
  Eigen::Vector2d rectifyLeftPixel(const Eigen::Vector2d& uv_px) const;
  Eigen::Vector2d rectifyRightPixel(const Eigen::Vector2d& uv_px) const;

  // Rectified left pixel with disparity d (px, > 0) → the point in Cl' (m), via Q.
  Eigen::Vector3d reprojectToRectified(double u, double v, double d) const;
  // The same point in the root frame R: X_RCl' · p_Cl'.
  Eigen::Vector3d reprojectToRoot(double u, double v, double d) const {
    return X_RClr_ * reprojectToRectified(u, v, d);
  }

  // Rectified left camera pose in R (updated on every update(), cached maps or not).
  const Eigen::Isometry3d& X_RClRect() const { return X_RClr_; }
  double baseline() const { return baseline_; }  // m
  double focalRect() const { return f_rect_; }   // px, f' of both rectified cameras
  Eigen::Vector2d principalRect() const { return {cx_rect_, cy_rect_}; }  // px, shared
  const Eigen::Matrix4d& Q() const { return Q_; }
  const Eigen::Matrix3d& R1() const { return R1_; }  // x_Cl' = R1 · x_Cl
  const Eigen::Matrix3d& R2() const { return R2_; }  // x_Cr' = R2 · x_Cr
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  bool poseUnchanged(const Eigen::Isometry3d& X_ClCr, const CameraIntrinsics& k) const;
  RectifyStatus recompute(const Eigen::Isometry3d& X_ClCr);

  RectifyParams params_;
  bool valid_ = false;
  int recompute_count_ = 0;
  CameraIntrinsics intrinsics_{};
  Eigen::Isometry3d X_ClCr_ = Eigen::Isometry3d::Identity();  // of the cached maps
  Eigen::Isometry3d X_RClr_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R1_ = Eigen::Matrix3d::Identity(), R2_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d H1_ = Eigen::Matrix3d::Identity(), H2_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d Q_ = Eigen::Matrix4d::Identity();
  double baseline_ = 0.0, f_rect_ = 0.0, cx_rect_ = 0.0, cy_rect_ = 0.0;
  cv::Mat map_l1_, map_l2_, map_r1_, map_r2_;  // CV_16SC2 + CV_16UC1 fixed-point maps
  cv::Mat map_lx_, map_ly_;                    // CV_32FC1 left maps for nearest remaps
};

}  // namespace ppsbed::core::stereo
