// oracle2d: noise statistics against the configured σ, dropout rate, determinism by seed, and
// the platform-independent variates (mt19937_64's standard-fixed output; Box–Muller moments).
#include "core/perception/keypoints/oracle2d.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/perception/keypoints/gaussian.hpp"

namespace ppsbed::core::keypoints {
namespace {

KeypointsInput truthInput(bool all_visible = true) {
  KeypointsInput in;
  TrueKeypoints2D t;
  for (int k = 0; k < kNumKeypoints; ++k) {
    t.points[k].uv_px = {10.0 * k + 5, 100.0 - 3 * k};
    t.points[k].visible = all_visible || k % 2 == 0;
  }
  in.truth = t;
  return in;
}

TEST(Variates, EngineIsTheStandardOne) {
  std::mt19937_64 rng;  // default seed 5489
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);  // [rand.predef]: 10000th output
}

TEST(Variates, UniformAndBoxMullerMoments) {
  std::mt19937_64 rng(7);
  const int n = 200000;
  double su = 0, sz = 0, szz = 0, sz4 = 0, sprod = 0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const auto [a, b] = boxMuller(rng);
    sz += a + b;
    szz += a * a + b * b;
    sz4 += a * a * a * a;
    sprod += a * b;
  }
  EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sz / (2 * n), 0.0, 5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(szz / (2 * n), 1.0, 5 * std::sqrt(2.0 / (2 * n)));
  EXPECT_NEAR(sz4 / n, 3.0, 5 * std::sqrt(96.0 / n));     // normal kurtosis
  EXPECT_NEAR(sprod / n, 0.0, 5 / std::sqrt(double(n)));  // the pair is uncorrelated
}

TEST(Oracle2D, NoiseHasTheConfiguredSpread) {
  Oracle2D oracle({.noise_px = 2.5, .dropout = 0.0, .seed = 3});
  const KeypointsInput in = truthInput();
  const int frames = 4000;
  double s = 0, ss = 0;
  int n = 0;
  for (int f = 0; f < frames; ++f) {
    const auto out = oracle.estimate(in);
    EXPECT_EQ(out.status, KeypointsStatus::kOk);
    for (int k = 0; k < kNumKeypoints; ++k) {
      ASSERT_TRUE(out.keypoints.points[k].valid);
      const Eigen::Vector2d e = out.keypoints.points[k].uv_px - in.truth->points[k].uv_px;
      s += e.x() + e.y();
      ss += e.squaredNorm();
      n += 2;
    }
  }
  EXPECT_NEAR(s / n, 0.0, 5 * 2.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(ss / n), 2.5, 5 * 2.5 / std::sqrt(2.0 * n));
}

TEST(Oracle2D, DropoutRateAndInvisiblePoints) {
  Oracle2D oracle({.noise_px = 0.0, .dropout = 0.3, .seed = 11});
  const KeypointsInput in = truthInput(false);
  int visible = 0, kept = 0;
  for (int f = 0; f < 3000; ++f) {
    const auto out = oracle.estimate(in);
    for (int k = 0; k < kNumKeypoints; ++k) {
      if (!in.truth->points[k].visible) {
        EXPECT_FALSE(out.keypoints.points[k].valid);
        continue;
      }
      ++visible;
      if (out.keypoints.points[k].valid) {
        ++kept;
        EXPECT_EQ(out.keypoints.points[k].uv_px, in.truth->points[k].uv_px);  // σ = 0
      }
    }
  }
  const double rate = 1.0 - double(kept) / visible;
  EXPECT_NEAR(rate, 0.3, 5 * std::sqrt(0.3 * 0.7 / visible));
}

TEST(Oracle2D, SameSeedSameBytesOtherSeedOtherNoise) {
  Oracle2D a({.noise_px = 1.0, .dropout = 0.2, .seed = 5}),
      b({.noise_px = 1.0, .dropout = 0.2, .seed = 5}),
      c({.noise_px = 1.0, .dropout = 0.2, .seed = 6});
  const KeypointsInput in = truthInput();
  bool differs = false;
  for (int f = 0; f < 50; ++f) {
    const auto ra = a.estimate(in), rb = b.estimate(in), rc = c.estimate(in);
    for (int k = 0; k < kNumKeypoints; ++k) {
      EXPECT_EQ(ra.keypoints.points[k].valid, rb.keypoints.points[k].valid);
      EXPECT_EQ(ra.keypoints.points[k].uv_px, rb.keypoints.points[k].uv_px);
      differs |= ra.keypoints.points[k].uv_px != rc.keypoints.points[k].uv_px;
    }
  }
  EXPECT_TRUE(differs);
  // reset() restarts the sequence.
  Oracle2D d({.noise_px = 1.0, .dropout = 0.2, .seed = 5});
  const auto first = d.estimate(in);
  d.estimate(in);
  d.reset();
  EXPECT_EQ(d.estimate(in).keypoints.points[3].uv_px, first.keypoints.points[3].uv_px);
}

TEST(Oracle2D, NobodyVisibleIsNoPerson) {
  Oracle2D oracle({});
  KeypointsInput in;
  in.truth = TrueKeypoints2D{};
  in.t = 1.25;
  const auto out = oracle.estimate(in);
  EXPECT_EQ(out.status, KeypointsStatus::kNoPerson);
  EXPECT_EQ(out.keypoints.t, 1.25);
  for (const auto& p : out.keypoints.points) EXPECT_FALSE(p.valid);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
