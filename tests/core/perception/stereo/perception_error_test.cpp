#include "core/perception/stereo/perception_error.hpp"

#include <gtest/gtest.h>

namespace st = ppsbed::core::stereo;
using ppsbed::core::Keypoint;

TEST(PerceptionError, ErrorsAndDropoutByHand) {
  st::PerceptionErrorLog log(10);
  ppsbed::core::Skeleton3D est, truth;
  ppsbed::core::Keypoints2D est2, truth2;
  truth.points[0] = {Eigen::Vector3d(-1, 0, 0.5), true};
  truth2.points[0] = {Eigen::Vector2d(100, 50), 1.0, true};
  // Frame 1: 3 cm off in 3D, (3, 4) px in 2D.
  est.points[0] = {Eigen::Vector3d(-1.03, 0, 0.5), true};
  est2.points[0] = {Eigen::Vector2d(103, 54), 0.9, true};
  auto f = log.add(est, truth, est2, truth2);
  EXPECT_NEAR(f.error3d_m[0], 0.03, 1e-12);
  EXPECT_NEAR(f.error2d_px[0], 5.0, 1e-12);
  EXPECT_EQ(f.error3d_m[1], -1.0);  // no truth: no error, not NaN
  // Frame 2: the estimate drops out.
  est.points[0].valid = false;
  est2.points[0].valid = false;
  f = log.add(est, truth, est2, truth2);
  EXPECT_EQ(f.error3d_m[0], -1.0);
  // Frames 3, 4: 1 cm and 5 cm.
  est.points[0] = {Eigen::Vector3d(-1, 0.01, 0.5), true};
  log.add(est, truth, est2, truth2);
  est.points[0] = {Eigen::Vector3d(-1, 0, 0.55), true};
  log.add(est, truth, est2, truth2);
  const auto s = log.summary(Keypoint::kHead);
  EXPECT_EQ(log.frames(), 4);
  EXPECT_EQ(s.frames_true, 4);
  EXPECT_EQ(s.frames_estimated, 3);
  EXPECT_NEAR(s.dropout_rate, 0.25, 1e-12);
  EXPECT_EQ(s.error3d_m.n, 3);
  EXPECT_NEAR(s.error3d_m.mean, 0.03, 1e-12);
  EXPECT_NEAR(s.error3d_m.median, 0.03, 1e-12);
  EXPECT_NEAR(s.error3d_m.max, 0.05, 1e-12);
  EXPECT_NEAR(s.error3d_m.rms, std::sqrt((0.0009 + 0.0001 + 0.0025) / 3), 1e-12);
  EXPECT_NEAR(s.dropout_rate2d, 0.75, 1e-12);
  EXPECT_EQ(s.error2d_px.n, 1);
  // A keypoint never present counts for nothing.
  const auto none = log.summary(Keypoint::kLeftAnkle);
  EXPECT_EQ(none.frames_true, 0);
  EXPECT_EQ(none.dropout_rate, 0.0);
  EXPECT_EQ(none.error3d_m.n, 0);
}

TEST(PerceptionError, Percentile95NearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const auto s = st::computeStats(v);
  EXPECT_EQ(s.p95, 95.0);
  EXPECT_EQ(s.median, 50.5);
}
