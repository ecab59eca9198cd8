// ROI geometry against hand-derived values, and the crop (cv::warpAffine with the affine
// matrix) against the point map, on a linear ramp image where bilinear sampling is exact.
#include "core/perception/keypoints/roi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ppsbed::core::keypoints {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Roi, UprightPersonHasNoRotation) {
  // Scale point straight above the hips (smaller v), 40 px away.
  const Roi r = roiFromAlignmentPoints({100, 200}, {100, 160});
  EXPECT_NEAR(r.rotation, 0.0, 1e-12);
  EXPECT_NEAR(r.side_px, 2 * 40 * 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(r.centre_px.x(), 100);
  EXPECT_DOUBLE_EQ(r.centre_px.y(), 200);
}

TEST(Roi, RotationFollowsTheBodyAxis) {
  // Head to the right of the hips: the crop's up must point to +u: rotation +90°.
  EXPECT_NEAR(roiFromAlignmentPoints({0, 0}, {10, 0}).rotation, kPi / 2, 1e-12);
  EXPECT_NEAR(roiFromAlignmentPoints({0, 0}, {-10, 0}).rotation, -kPi / 2, 1e-12);
  // Upside down: ±180°, wrapped into (−π, π].
  EXPECT_NEAR(std::abs(roiFromAlignmentPoints({0, 0}, {0, 10}).rotation), kPi, 1e-12);
  // 45° towards the right.
  EXPECT_NEAR(roiFromAlignmentPoints({0, 0}, {10, -10}).rotation, kPi / 4, 1e-12);
}

TEST(Roi, CropPointsMapToTheRotatedSquare) {
  Roi r;
  r.centre_px = {50, 60};
  r.side_px = 100;
  r.rotation = kPi / 2;
  const int n = 256;
  // Crop centre -> ROI centre; crop top-centre (the person's up) -> centre + side/2 along +u.
  const Eigen::Vector2d c = cropToImage(r, n, {128, 128});
  EXPECT_NEAR(c.x(), 50, 1e-9);
  EXPECT_NEAR(c.y(), 60, 1e-9);
  const Eigen::Vector2d top = cropToImage(r, n, {128, 0});
  EXPECT_NEAR(top.x(), 100, 1e-9);
  EXPECT_NEAR(top.y(), 60, 1e-9);
  // Crop right-centre -> down in the image (clockwise turn of 90°).
  const Eigen::Vector2d right = cropToImage(r, n, {256, 128});
  EXPECT_NEAR(right.x(), 50, 1e-9);
  EXPECT_NEAR(right.y(), 110, 1e-9);
}

TEST(Roi, LetterboxHoldsTheWholeImage) {
  const Roi r = letterboxRoi(320, 240);
  EXPECT_DOUBLE_EQ(r.side_px, 320);
  const Eigen::Vector2d tl = cropToImage(r, 224, {0, 0});
  const Eigen::Vector2d br = cropToImage(r, 224, {224, 224});
  EXPECT_NEAR(tl.x(), 0, 1e-9);
  EXPECT_NEAR(tl.y(), -40, 1e-9);  // 40 px of padding above and below
  EXPECT_NEAR(br.x(), 320, 1e-9);
  EXPECT_NEAR(br.y(), 280, 1e-9);
}

TEST(Roi, CropSamplesWhereThePointMapSays) {
  // f(u, v) = 0.5 u + 0.25 v + 3 at pixel index (u, v): bilinear sampling reproduces it exactly.
  cv::Mat img(120, 160, CV_32F);
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) img.at<float>(v, u) = 0.5f * u + 0.25f * v + 3.0f;
  Roi r;
  r.centre_px = {80, 60};
  r.side_px = 50;
  r.rotation = 0.6;
  const int n = 32;
  const cv::Mat crop = cropRoi(img, r, n, cv::BORDER_REPLICATE);
  ASSERT_EQ(crop.rows, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Pixel (j, i) of the crop spans [j, j+1] x [i, i+1]: its centre is (j+0.5, i+0.5).
      const Eigen::Vector2d p = cropToImage(r, n, {j + 0.5, i + 0.5}) - Eigen::Vector2d(0.5, 0.5);
      // warpAffine quantises sample positions to 1/32 px (INTER_BITS = 5): up to
      // (0.5 + 0.25) / 32 = 0.023 here; a half-pixel convention slip would cost 0.375.
      EXPECT_NEAR(crop.at<float>(i, j), 0.5 * p.x() + 0.25 * p.y() + 3.0, 0.025) << i << "," << j;
    }
  }
}

}  // namespace
}  // namespace ppsbed::core::keypoints
