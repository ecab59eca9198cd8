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

TEST(PerceptionError, Percentile99NearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 200; ++i) v.push_back(i);
  EXPECT_EQ(st::computeStats(v).p99, 198.0);  // ceil(0.99 · 200) = 198th
  EXPECT_EQ(st::computeStats({3.0, 1.0, 2.0}).p99, 3.0);
}

// With the camera's centre, errors also go by the truth's range: < 0.3, 0.3–0.5, ≥ 0.5 m;
// the pooled statistics hold every keypoint's errors.
TEST(PerceptionError, ByRangeAndPooled) {
  st::PerceptionErrorLog log;
  const Eigen::Vector3d camera(0, 0, 0);
  ppsbed::core::Skeleton3D est, truth;
  ppsbed::core::Keypoints2D est2, truth2;
  const int hand = static_cast<int>(Keypoint::kLeftHand), head = static_cast<int>(Keypoint::kHead);
  for (const double r : {0.25, 0.4, 0.45, 0.8}) {
    truth.points[hand] = {Eigen::Vector3d(r, 0, 0), true};
    est.points[hand] = {Eigen::Vector3d(r, 0.01 * r * 10, 0), r != 0.45};  // 0.45 m: dropped
    truth.points[head] = {Eigen::Vector3d(1.0, 0, 0), true};
    est.points[head] = {Eigen::Vector3d(1.0, 0, 0.02), true};
    log.add(est, truth, est2, truth2, &camera);
  }
  const auto s = log.summary(Keypoint::kLeftHand);
  EXPECT_EQ(s.by_range[0].frames_true, 1);
  EXPECT_NEAR(s.by_range[0].error3d_m.median, 0.025, 1e-12);
  EXPECT_EQ(s.by_range[1].frames_true, 2);
  EXPECT_NEAR(s.by_range[1].dropout_rate, 0.5, 1e-12);
  EXPECT_NEAR(s.by_range[1].error3d_m.median, 0.04, 1e-12);
  EXPECT_EQ(s.by_range[2].frames_true, 1);
  EXPECT_NEAR(s.by_range[2].error3d_m.p99, 0.08, 1e-12);
  const auto pooled = log.pooled3d();
  EXPECT_EQ(pooled.n, 3 + 4);
  EXPECT_NEAR(pooled.max, 0.08, 1e-12);
  EXPECT_NEAR(pooled.median, 0.02, 1e-12);  // the head's four 2 cm among 2.5, 4, 8 cm
  // Without the camera nothing is binned.
  st::PerceptionErrorLog plain;
  plain.add(est, truth, est2, truth2);
  EXPECT_EQ(plain.summary(Keypoint::kHead).by_range[2].frames_true, 0);
}

// The dropout over the frames where the keypoint is wholly in view: of four frames at 0.8 m,
// two with the hand wholly in view (one of them missed) and two leaving the image (both
// missed): dropout 3/4 over all, 1/2 in view.
TEST(PerceptionError, DropoutWhollyInView) {
  st::PerceptionErrorLog log;
  const Eigen::Vector3d camera(0, 0, 0);
  ppsbed::core::Skeleton3D est, truth;
  ppsbed::core::Keypoints2D est2, truth2;
  const int hand = static_cast<int>(Keypoint::kRightHand);
  const std::array<bool, 4> in_view = {true, true, false, false},
                            seen = {true, false, false, false};
  for (int f = 0; f < 4; ++f) {
    std::array<bool, ppsbed::core::kNumKeypoints> mask{};
    mask[hand] = in_view[f];
    truth.points[hand] = {Eigen::Vector3d(0.8, 0, 0), true};
    est.points[hand] = {Eigen::Vector3d(0.8, 0.01, 0), seen[f]};
    log.add(est, truth, est2, truth2, &camera, &mask);
  }
  const auto summary = log.summary(Keypoint::kRightHand);
  const auto& bin = summary.by_range[2];
  EXPECT_EQ(bin.frames_true, 4);
  EXPECT_NEAR(bin.dropout_rate, 0.75, 1e-12);
  EXPECT_EQ(bin.frames_in_view, 2);
  EXPECT_EQ(bin.estimated_in_view, 1);
  EXPECT_NEAR(bin.dropout_in_view, 0.5, 1e-12);
  // Without the mask no frame counts as in view (and the dropout in view is 0, not NaN).
  st::PerceptionErrorLog plain;
  plain.add(est, truth, est2, truth2, &camera);
  EXPECT_EQ(plain.summary(Keypoint::kRightHand).by_range[2].frames_in_view, 0);
  EXPECT_EQ(plain.summary(Keypoint::kRightHand).by_range[2].dropout_in_view, 0.0);
}

// A keypoint passed on while its truth is hidden (behind the robot's arm, outside the image)
// is scored against that truth only with HiddenTruth::kScored, and apart from the seen ones:
// a hand seen 2 cm off in two frames, then guessed 0.6 m and 0.1 m off while hidden, and
// once hidden and not passed on.
TEST(PerceptionError, HiddenTruthIsScoredApartFromTheSeen) {
  const Eigen::Vector3d camera(0, 0, 0);
  ppsbed::core::Skeleton3D est, truth;
  ppsbed::core::Keypoints2D est2, truth2;
  const int hand = static_cast<int>(Keypoint::kRightHand);
  const std::array<bool, 5> seen = {true, true, false, false, false},
                            passed = {true, true, true, true, false};
  const std::array<double, 5> off = {0.02, 0.02, 0.6, 0.1, 0.0};
  st::PerceptionErrorLog log, absent;
  for (int f = 0; f < 5; ++f) {
    truth.points[hand] = {Eigen::Vector3d(1.0, 0, 0), seen[f]};
    est.points[hand] = {Eigen::Vector3d(1.0, off[f], 0), passed[f]};
    const auto frame =
        log.add(est, truth, est2, truth2, &camera, nullptr, st::HiddenTruth::kScored);
    EXPECT_EQ(frame.error3d_m[hand] >= 0.0, seen[f]) << "frame " << f;
    absent.add(est, truth, est2, truth2, &camera);
  }
  const auto s = log.summary(Keypoint::kRightHand);
  EXPECT_EQ(s.frames_true, 2);  // the seen statistics are unchanged by the hidden frames
  EXPECT_NEAR(s.error3d_m.max, 0.02, 1e-12);
  const auto h = log.hidden3d(Keypoint::kRightHand);
  EXPECT_EQ(h.n, 2);
  EXPECT_NEAR(h.max, 0.6, 1e-12);
  EXPECT_NEAR(h.median, 0.35, 1e-12);
  EXPECT_EQ(log.hiddenAtLeast(Keypoint::kRightHand, 0.25), 1);
  EXPECT_EQ(log.hiddenAtLeast(0.1), 2);  // at least: 0.1 m counts
  EXPECT_EQ(log.pooledHidden3d().n, 2);
  const auto all = log.pooledPassed3d();
  EXPECT_EQ(all.n, 4);
  EXPECT_NEAR(all.max, 0.6, 1e-12);
  EXPECT_NEAR(all.median, 0.06, 1e-12);  // (0.02 + 0.1) / 2
  EXPECT_EQ(log.pooled3d().n, 2);
  // Without kScored a hidden truth is absent: nothing is scored for it.
  EXPECT_EQ(absent.pooledHidden3d().n, 0);
  EXPECT_EQ(absent.pooledPassed3d().n, 2);
}

// A hidden hand guessed onto the person's chest is far from its own truth but on the
// skeleton; one guessed onto the room 0.5 m in front of the person is off it.
TEST(PerceptionError, HiddenGuessesAreMeasuredAgainstTheWholeSkeleton) {
  ppsbed::core::Skeleton3D est, truth;
  ppsbed::core::Keypoints2D est2, truth2;
  for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k)
    truth.points[k] = {Eigen::Vector3d(0, 0, 2.0 - 0.1 * k), true};  // a vertical line
  const int hand = static_cast<int>(Keypoint::kRightHand);
  truth.points[hand] = {Eigen::Vector3d(0, -0.6, 1.0), false};  // hidden, to the side
  st::PerceptionErrorLog log;
  est.points[hand] = {Eigen::Vector3d(0, 0, 1.5), true};  // on the line
  log.add(est, truth, est2, truth2, nullptr, nullptr, st::HiddenTruth::kScored);
  est.points[hand] = {Eigen::Vector3d(0.5, 0, 1.5), true};  // 0.5 m in front of it
  log.add(est, truth, est2, truth2, nullptr, nullptr, st::HiddenTruth::kScored);
  EXPECT_EQ(log.hiddenAtLeast(0.25), 2);
  const auto off = log.hiddenOffSkeleton();
  ASSERT_EQ(off.n, 2);
  EXPECT_NEAR(off.max, 0.5, 1e-12);
  EXPECT_LT(off.median, 0.5);
  EXPECT_EQ(log.hiddenOffSkeletonAtLeast(0.25), 1);
}
