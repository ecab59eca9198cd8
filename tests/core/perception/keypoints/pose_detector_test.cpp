// Anchor layout, decoding and weighted NMS of the person detector, on hand-made raw outputs.
#include "core/perception/keypoints/pose_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppsbed::core::keypoints {
namespace {

TEST(DetectorAnchors, LayoutMatchesTheNetwork) {
  const auto a = blazePoseDetectorAnchors();
  // 28² cells × 2 (stride 8) + 14² × 2 (stride 16) + 7² × 6 (three stride-32 layers).
  ASSERT_EQ(a.size(), 2254u);
  EXPECT_DOUBLE_EQ(a[0].x, 0.5 / 28);
  EXPECT_DOUBLE_EQ(a[1].x, 0.5 / 28);  // the 2 anchors of a cell share its centre
  EXPECT_DOUBLE_EQ(a[2].x, 1.5 / 28);
  EXPECT_DOUBLE_EQ(a[2 * 28].y, 1.5 / 28);  // next row
  EXPECT_DOUBLE_EQ(a[1568].x, 0.5 / 14);
  EXPECT_DOUBLE_EQ(a[1568 + 392].x, 0.5 / 7);
  EXPECT_DOUBLE_EQ(a[1568 + 392 + 5].x, 0.5 / 7);
  EXPECT_DOUBLE_EQ(a[1568 + 392 + 6].x, 1.5 / 7);
  EXPECT_DOUBLE_EQ(a.back().x, 6.5 / 7);
  EXPECT_DOUBLE_EQ(a.back().y, 6.5 / 7);
}

TEST(DetectorDecoding, OffsetsAreInInputPixelsFromTheAnchor) {
  std::vector<Anchor> anchors = {{0.25, 0.5}, {0.75, 0.5}};
  std::vector<float> boxes(24, 0.0f), logits = {2.0f, -3.0f};
  const float raw[12] = {22.4f, -11.2f, 44.8f, 67.2f, 0, 0, 11.2f, -22.4f, 0, 0, 0, 0};
  std::copy(raw, raw + 12, boxes.begin());
  const auto d = decodeDetections(boxes.data(), logits.data(), anchors, 224.0, 0.5);
  ASSERT_EQ(d.size(), 1u);  // sigmoid(−3) = 0.047 < 0.5
  EXPECT_NEAR(d[0].score, 1.0 / (1.0 + std::exp(-2.0)), 1e-12);
  EXPECT_NEAR(d[0].box_centre_px.x(), 0.25 + 0.1, 1e-6);
  EXPECT_NEAR(d[0].box_centre_px.y(), 0.5 - 0.05, 1e-6);
  EXPECT_NEAR(d[0].box_size_px.x(), 0.2, 1e-6);
  EXPECT_NEAR(d[0].box_size_px.y(), 0.3, 1e-6);
  EXPECT_NEAR(d[0].keypoints_px[0].x(), 0.25, 1e-6);
  EXPECT_NEAR(d[0].keypoints_px[1].x(), 0.30, 1e-6);
  EXPECT_NEAR(d[0].keypoints_px[1].y(), 0.40, 1e-6);
}

PoseDetection det(double score, double x, double y, double s) {
  PoseDetection d;
  d.score = score;
  d.box_centre_px = {x, y};
  d.box_size_px = {s, s};
  for (auto& k : d.keypoints_px) k = {x, y};
  return d;
}

TEST(DetectorNms, MergesOverlapsByScoreWeightKeepsSeparate) {
  // Two boxes overlapping with IoU 0.6/1.4 = 0.43 (> 0.3) and one far away.
  std::vector<PoseDetection> in = {det(0.6, 0.2, 0.0, 1.0), det(0.9, 0.0, 0.0, 1.0),
                                   det(0.7, 5.0, 5.0, 1.0)};
  const auto out = weightedNms(in, 0.3);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].score, 0.9);
  EXPECT_NEAR(out[0].box_centre_px.x(), (0.9 * 0.0 + 0.6 * 0.2) / 1.5, 1e-12);
  EXPECT_NEAR(out[0].keypoints_px[2].x(), (0.6 * 0.2) / 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(out[1].score, 0.7);
  EXPECT_DOUBLE_EQ(out[1].box_centre_px.x(), 5.0);
  // Low overlap (IoU 0.2/1.8 = 0.11) is not merged.
  EXPECT_EQ(weightedNms({det(0.9, 0, 0, 1), det(0.8, 0.8, 0, 1)}, 0.3).size(), 2u);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
