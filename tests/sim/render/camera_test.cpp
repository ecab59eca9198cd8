#include "sim/render/camera.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ppsbed::sim::render {
namespace {

// Window coordinates of p_C through the clip matrix, as OpenGL computes them.
Eigen::Vector3d window(const core::CameraIntrinsics& k, const Eigen::Matrix4f& M,
                       const Eigen::Vector3d& p_C) {
  const Eigen::Vector4d clip = M.cast<double>() * p_C.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) / 2 * k.width, (ndc.y() + 1) / 2 * k.height, (ndc.z() + 1) / 2};
}

TEST(Camera, ClipMatrixPutsPixelCentresAtHalfIntegers) {
  core::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 500;
  k.fy = 520;
  k.cx = 317.3;
  k.cy = 241.9;
  const Eigen::Matrix4f M = clipFromCamera(k, 0.05, 10.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-1, 1), z(0.1, 8);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    const Eigen::Vector3d w = window(k, M, p);
    // OpenCV pixel of p, independent of the matrix.
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    EXPECT_NEAR(w.x(), u + 0.5, 1e-3);
    EXPECT_NEAR(w.y(), v + 0.5, 1e-3);
  }
}

TEST(Camera, LinearDepthInvertsTheDepthBufferMapping) {
  const core::CameraIntrinsics k;
  const double n = 0.02, f = 20.0;
  const Eigen::Matrix4f M = clipFromCamera(k, n, f);
  for (double z : {0.02, 0.05, 0.3, 1.0, 2.5, 7.0, 19.0}) {
    const double d = window(k, M, {0.01, -0.02, z}).z();
    EXPECT_NEAR(linearDepth(static_cast<float>(d), n, f), z, 1e-5 * z * z + 1e-6) << z;
  }
  // The near plane maps to 0 and the cleared buffer (1) to "nothing".
  EXPECT_NEAR(window(k, M, {0, 0, n}).z(), 0.0, 1e-6);
  EXPECT_EQ(linearDepth(1.0f, n, f), 0.0f);
}

TEST(Camera, ProjectAndBackProjectAreInverse) {
  const core::CameraIntrinsics k;
  const Eigen::Vector3d p(0.1, -0.3, 1.7);
  const Eigen::Vector2d uv = projectPixel(k, p);
  EXPECT_NEAR(uv.x(), 257.34 * 0.1 / 1.7 + 160, 1e-12);
  EXPECT_TRUE(backProject(k, uv.x(), uv.y(), 1.7).isApprox(p, 1e-12));
}

TEST(Camera, BadIntrinsicsAreRejectedByName) {
  core::CameraIntrinsics k;
  k.width = 0;
  EXPECT_THROW(
      {
        try {
          checkIntrinsics(k);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("width"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  k = {};
  k.fy = -1;
  EXPECT_THROW(checkIntrinsics(k), std::invalid_argument);
  k = {};
  k.cx = std::nan("");
  EXPECT_THROW(checkIntrinsics(k), std::invalid_argument);
  EXPECT_NO_THROW(checkIntrinsics(core::CameraIntrinsics{}));
}

}  // namespace
}  // namespace ppsbed::sim::render
