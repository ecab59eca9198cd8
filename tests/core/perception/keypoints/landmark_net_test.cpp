// Heatmap refinement on hand-made heatmaps (no network needed).
#include "core/perception/keypoints/landmark_net.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppsbed::core::keypoints {
namespace {

double logit(double p) { return std::log(p / (1 - p)); }

TEST(HeatmapRefinement, MovesToTheWeightedCellMeanOfTheWindow) {
  const int h = 64, w = 64, c = 2;
  std::vector<float> hm(static_cast<size_t>(h * w * c), static_cast<float>(logit(1e-6)));
  // Channel 0: probability 0.9 at cell (col 20, row 30) and 0.6 at (22, 30); ~0 elsewhere.
  hm[(30 * w + 20) * c + 0] = static_cast<float>(logit(0.9));
  hm[(30 * w + 22) * c + 0] = static_cast<float>(logit(0.6));
  // Channel 1: all cells at 0.3 < 0.5: no refinement.
  for (int i = 0; i < h * w; ++i)
    hm[static_cast<size_t>(i * c + 1)] = static_cast<float>(logit(0.3));
  std::vector<Eigen::Vector2d> pts = {{21.4 / 64, 29.2 / 64}, {0.5, 0.5}};
  refineFromHeatmap(hm.data(), h, w, c, pts);
  // The window: cols 18..24, rows 26..32 around cell (21, 29); 47 cells at 1e-6.
  double sum = 0, sum_col = 0, sum_row = 0;
  for (int row = 26; row <= 32; ++row) {
    for (int col = 18; col <= 24; ++col) {
      const double p = row == 30 && col == 20 ? 0.9 : row == 30 && col == 22 ? 0.6 : 1e-6;
      sum += p;
      sum_col += p * col;
      sum_row += p * row;
    }
  }
  EXPECT_NEAR(pts[0].x(), sum_col / sum / 64, 1e-6);
  EXPECT_NEAR(pts[0].y(), sum_row / sum / 64, 1e-6);
  EXPECT_DOUBLE_EQ(pts[1].x(), 0.5);
  EXPECT_DOUBLE_EQ(pts[1].y(), 0.5);
}

TEST(HeatmapRefinement, FarPeaksAndOutsidePointsAreIgnored) {
  const int h = 64, w = 64, c = 1;
  std::vector<float> hm(static_cast<size_t>(h * w), static_cast<float>(logit(1e-6)));
  hm[10 * w + 10] = static_cast<float>(logit(0.99));  // 10 cells away from the point below
  std::vector<Eigen::Vector2d> pts = {{20.5 / 64, 20.5 / 64}};
  refineFromHeatmap(hm.data(), h, w, c, pts);
  EXPECT_DOUBLE_EQ(pts[0].x(), 20.5 / 64);  // the peak is outside the 7 x 7 window
  std::vector<Eigen::Vector2d> outside = {{-0.1, 0.5}, {0.5, 1.2}};
  refineFromHeatmap(hm.data(), h, w, c, outside);
  EXPECT_DOUBLE_EQ(outside[0].x(), -0.1);
  EXPECT_DOUBLE_EQ(outside[1].y(), 1.2);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
