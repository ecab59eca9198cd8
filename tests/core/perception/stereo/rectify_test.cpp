// Rectification from the eye poses: true correspondences on one row, reprojection to the
// true 3D point, maps consistent with the point mapping, caching under neck motion, and the
// URDF eye chains as pose source.
#include "core/perception/stereo/rectify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/kinematics/chain.hpp"
#include "synthetic_scene.hpp"

namespace st = ppsbed::core::stereo;
using ppsbed::core::CameraIntrinsics;
using ppsbed::test::icubEyePoses;
using ppsbed::test::project;

namespace {
constexpr double kDeg = M_PI / 180.0;

bool inside(const CameraIntrinsics& k, const Eigen::Vector2d& uv) {
  return uv.allFinite() && uv.x() >= 0 && uv.y() >= 0 && uv.x() <= k.width - 1 &&
         uv.y() <= k.height - 1;
}

// Points in front of the head on a grid of directions and depths, seen by both eyes.
std::vector<Eigen::Vector3d> visiblePoints(const CameraIntrinsics& k,
                                           const Eigen::Isometry3d& X_RCl,
                                           const Eigen::Isometry3d& X_RCr) {
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d mid = 0.5 * (X_RCl.translation() + X_RCr.translation());
  const Eigen::Vector3d fwd = (X_RCl.linear().col(2) + X_RCr.linear().col(2)).normalized();
  const Eigen::Vector3d right = X_RCl.linear().col(0), down = X_RCl.linear().col(1);
  for (double depth : {0.35, 0.6, 1.0, 2.0, 4.0})
    for (double a = -0.5; a <= 0.5; a += 0.1)
      for (double b = -0.4; b <= 0.4; b += 0.1) {
        const Eigen::Vector3d p = mid + depth * (fwd + a * right + b * down);
        if (inside(k, project(k, X_RCl, p)) && inside(k, project(k, X_RCr, p))) pts.push_back(p);
      }
  return pts;
}
}  // namespace

class RectifyAngles : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(RectifyAngles, TrueCorrespondencesShareARowAndReprojectToThePoint) {
  const auto [vergence_deg, version_deg, tilt_deg] = GetParam();
  const CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  icubEyePoses(version_deg * kDeg, vergence_deg * kDeg, tilt_deg * kDeg, X_RCl, X_RCr);
  st::Rectifier rect;
  ASSERT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  EXPECT_NEAR(rect.baseline(), 0.068, 1e-9);

  const auto pts = visiblePoints(k, X_RCl, X_RCr);
  ASSERT_GT(pts.size(), 100u);
  double worst_row = 0.0;
  for (const auto& p : pts) {
    const Eigen::Vector2d l = rect.rectifyLeftPixel(project(k, X_RCl, p));
    const Eigen::Vector2d r = rect.rectifyRightPixel(project(k, X_RCr, p));
    worst_row = std::max(worst_row, std::abs(l.y() - r.y()));
    const double d = l.x() - r.x();
    ASSERT_GT(d, 0.0);
    // Depth along the rectified optical axis from the geometry alone: d = f'·b / Z'.
    const double z_rect = (rect.X_RClRect().inverse() * p).z();
    EXPECT_NEAR(d, rect.focalRect() * 0.068 / z_rect, 1e-6 * d);
    const Eigen::Vector3d back = rect.reprojectToRoot(l.x(), l.y(), d);
    EXPECT_LT((back - p).norm(), 1e-6 * (p - X_RCl.translation()).norm());
  }
  EXPECT_LT(worst_row, 0.5);
}

INSTANTIATE_TEST_SUITE_P(VergenceVersion, RectifyAngles,
                         ::testing::Combine(::testing::Values(0.0, 5.0, 10.0, 20.0),
                                            ::testing::Values(-15.0, 0.0, 15.0),
                                            ::testing::Values(0.0, 10.0)));

TEST(Rectify, PointMappingEqualsUndistortPointsWithR1P1) {
  const CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  icubEyePoses(8 * kDeg, 12 * kDeg, 0.0, X_RCl, X_RCr);
  st::Rectifier rect;
  ASSERT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  // Independent: OpenCV's own stereoRectify + undistortPoints from the same relative pose.
  const Eigen::Isometry3d X_CrCl = X_RCr.inverse() * X_RCl;
  cv::Matx33d R, K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = X_CrCl.linear()(i, j);
  const cv::Vec3d T(X_CrCl.translation().x(), X_CrCl.translation().y(), X_CrCl.translation().z());
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, cv::noArray(), K, cv::noArray(), cv::Size(k.width, k.height), R, T, R1, R2,
                    P1, P2, Q, cv::CALIB_ZERO_DISPARITY, st::RectifyParams{}.alpha);
  std::vector<cv::Point2d> src = {{0, 0}, {319, 0}, {160, 120}, {12.5, 200.25}, {300, 239}};
  std::vector<cv::Point2d> dst;
  cv::undistortPoints(src, dst, K, cv::noArray(), R1, P1);
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector2d m = rect.rectifyLeftPixel({src[i].x, src[i].y});
    EXPECT_NEAR(m.x(), dst[i].x, 1e-6);
    EXPECT_NEAR(m.y(), dst[i].y, 1e-6);
  }
}

TEST(Rectify, RemapMapsAgreeWithThePointMapping) {
  const CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  icubEyePoses(-10 * kDeg, 15 * kDeg, 5 * kDeg, X_RCl, X_RCr);
  st::Rectifier rect;
  ASSERT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  // Images holding their own pixel coordinates: remapped, each rectified pixel holds the
  // original location it samples; mapped forward it must land back on itself.
  cv::Mat u(k.height, k.width, CV_32FC1), v(k.height, k.width, CV_32FC1);
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      u.at<float>(y, x) = static_cast<float>(x);
      v.at<float>(y, x) = static_cast<float>(y);
    }
  cv::Mat ur, vr;
  rect.remap(u, v, ur, vr);  // "right" = v through the right maps: only check the left
  cv::Mat ul, vl;
  rect.remapLeft(u, ul, false);
  rect.remapLeft(v, vl, false);
  int checked = 0;
  for (int y = 5; y < k.height - 5; y += 7)
    for (int x = 5; x < k.width - 5; x += 7) {
      const double su = ul.at<float>(y, x), sv = vl.at<float>(y, x);
      if (su < 1 || sv < 1 || su > k.width - 2 || sv > k.height - 2) continue;  // off-image
      const Eigen::Vector2d back = rect.rectifyLeftPixel({su, sv});
      EXPECT_NEAR(back.x(), x, 0.1);
      EXPECT_NEAR(back.y(), y, 0.1);
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

TEST(Rectify, NeckMotionMovesTheFrameWithoutRecomputingMaps) {
  const CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  icubEyePoses(5 * kDeg, 10 * kDeg, 0.0, X_RCl, X_RCr);
  st::Rectifier rect;
  ASSERT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  EXPECT_EQ(rect.recomputeCount(), 1);
  Eigen::Isometry3d neck = Eigen::Isometry3d::Identity();
  neck.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  neck.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
  Eigen::Isometry3d X_RCl2, X_RCr2;
  icubEyePoses(5 * kDeg, 10 * kDeg, 0.0, X_RCl2, X_RCr2, neck);
  ASSERT_EQ(rect.update(k, X_RCl2, X_RCr2), st::RectifyStatus::kOk);
  EXPECT_EQ(rect.recomputeCount(), 1);
  const Eigen::Vector3d p = 0.5 * (X_RCl2.translation() + X_RCr2.translation()) +
                            0.8 * X_RCl2.linear().col(2) + 0.1 * X_RCl2.linear().col(0);
  const Eigen::Vector2d l = rect.rectifyLeftPixel(project(k, X_RCl2, p));
  const Eigen::Vector2d r = rect.rectifyRightPixel(project(k, X_RCr2, p));
  EXPECT_LT((rect.reprojectToRoot(l.x(), l.y(), l.x() - r.x()) - p).norm(), 1e-6);
  // An eye movement does recompute.
  icubEyePoses(5 * kDeg, 12 * kDeg, 0.0, X_RCl2, X_RCr2, neck);
  ASSERT_EQ(rect.update(k, X_RCl2, X_RCr2), st::RectifyStatus::kOk);
  EXPECT_EQ(rect.recomputeCount(), 2);
}

// The same row property with the eye poses from the URDF model's eye chains (encoders).
TEST(Rectify, RowsAgreeWithUrdfEyeChains) {
  namespace kin = ppsbed::core::kinematics;
  const kin::RobotModel robot =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  const kin::ChainModel cl = kin::makeChain(robot, "root_link", "l_eye_camera");
  const kin::ChainModel cr = kin::makeChain(robot, "root_link", "r_eye_camera");
  kin::ChainState sl(cl), sr(cr);
  const auto names = robot.positionNames();
  auto index = [&](const std::string& n) {
    return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const CameraIntrinsics k;
  // q = 0: the model's eyes where the spec puts them (and as our synthetic head has them).
  {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.numPositions());
    kin::forwardKinematics(cl, sl, kin::chainPositions(cl, q));
    kin::forwardKinematics(cr, sr, kin::chainPositions(cr, q));
    Eigen::Isometry3d X_RCl, X_RCr;
    icubEyePoses(0, 0, 0, X_RCl, X_RCr);
    EXPECT_LT((sl.X_BT.translation() - X_RCl.translation()).norm(), 1e-3);
    EXPECT_LT((sr.X_BT.translation() - X_RCr.translation()).norm(), 1e-3);
    EXPECT_LT((sl.X_BT.linear() - X_RCl.linear()).norm(), 1e-3);
  }
  st::Rectifier rect;
  for (double vergence : {0.0, 10.0, 20.0})
    for (double version : {-15.0, 15.0}) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.numPositions());
      q[index("l_eye_pan")] = (version + vergence / 2) * kDeg;
      q[index("r_eye_pan")] = (version - vergence / 2) * kDeg;
      q[index("neck_pitch")] = -10 * kDeg;
      q[index("neck_yaw")] = 20 * kDeg;
      q[index("torso_pitch")] = 10 * kDeg;
      kin::forwardKinematics(cl, sl, kin::chainPositions(cl, q));
      kin::forwardKinematics(cr, sr, kin::chainPositions(cr, q));
      ASSERT_EQ(rect.update(k, sl.X_BT, sr.X_BT), st::RectifyStatus::kOk)
          << vergence << " " << version;
      const auto pts = visiblePoints(k, sl.X_BT, sr.X_BT);
      ASSERT_GT(pts.size(), 50u);
      for (const auto& p : pts) {
        const Eigen::Vector2d l = rect.rectifyLeftPixel(project(k, sl.X_BT, p));
        const Eigen::Vector2d r = rect.rectifyRightPixel(project(k, sr.X_BT, p));
        ASSERT_LT(std::abs(l.y() - r.y()), 0.5);
        EXPECT_LT((rect.reprojectToRoot(l.x(), l.y(), l.x() - r.x()) - p).norm(), 1e-5);
      }
    }
}
