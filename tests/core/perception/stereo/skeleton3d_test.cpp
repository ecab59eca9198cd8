// skeleton3D on synthetic (analytic) disparity: window means, validity, temporal median,
// hold and obstacles.
#include "core/perception/stereo/skeleton3d.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/perception/stereo/disparity.hpp"
#include "core/perception/stereo/plausibility.hpp"
#include "scene_fixtures.hpp"

namespace st = ppsbed::core::stereo;
namespace t = ppsbed::test;
using ppsbed::core::CameraIntrinsics;
using ppsbed::core::Keypoint;
using ppsbed::core::Keypoints2D;
using ppsbed::core::Skeleton3D;

namespace {
constexpr double kDeg = M_PI / 180.0;

// The exact disparity of every rectified left pixel, by ray casting the scene from Cl'.
cv::Mat analyticDisparity(const st::Rectifier& rect, const t::Scene& scene) {
  const auto& k = rect.intrinsics();
  cv::Mat d(k.height, k.width, CV_32FC1);
  const Eigen::Isometry3d& X = rect.X_RClRect();
  const double f = rect.focalRect();
  const Eigen::Vector2d c = rect.principalRect();
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      const Eigen::Vector3d ray_C((x - c.x()) / f, (y - c.y()) / f, 1.0);
      const Eigen::Vector3d dir = (X.linear() * ray_C).normalized();
      const t::RayHit h = t::castRay(scene, X.translation(), dir);
      if (h.id < 0) {
        d.at<float>(y, x) = st::kInvalidDisparity;
        continue;
      }
      const double z = h.distance * dir.dot(X.linear().col(2));
      d.at<float>(y, x) = static_cast<float>(f * rect.baseline() / z);
    }
  return d;
}

struct Rig {
  CameraIntrinsics k;
  Eigen::Isometry3d X_RCl, X_RCr;
  st::Rectifier rect;
  explicit Rig(double version = 5 * kDeg, double vergence = 10 * kDeg) {
    t::icubEyePoses(version, vergence, 0.0, X_RCl, X_RCr);
    EXPECT_EQ(rect.update(k, X_RCl, X_RCr), st::RectifyStatus::kOk);
  }
  // The scene point seen through an original left pixel.
  Eigen::Vector3d surfaceAt(const t::Scene& s, const Eigen::Vector2d& uv) const {
    const Eigen::Vector3d d = t::pixelRay(k, X_RCl, uv.x(), uv.y());
    return X_RCl.translation() + t::castRay(s, X_RCl.translation(), d).distance * d;
  }
};

Keypoints2D oneKeypoint(Keypoint which, const Eigen::Vector2d& uv, double conf = 1.0) {
  Keypoints2D kp;
  kp.points[static_cast<int>(which)] = {uv, conf, true};
  return kp;
}
}  // namespace

TEST(MeasureSkeleton, PlaneAtKnownDepthWithinOnePercent) {
  for (double z : {0.5, 1.0, 2.0, 3.5}) {
    Rig s;
    t::Scene scene;
    scene.planes.push_back({t::inFront(z), Eigen::Vector3d(1.0, 0.2, -0.1).normalized()});
    const cv::Mat disp = analyticDisparity(s.rect, scene);
    for (const Eigen::Vector2d& uv :
         {Eigen::Vector2d(160, 120), Eigen::Vector2d(230.3, 60.7), Eigen::Vector2d(120.6, 200.2)}) {
      st::Skeleton3DParams p;
      Skeleton3D raw;
      st::MeasureInfo info;
      st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kHead, uv), p, raw, info);
      ASSERT_TRUE(raw.points[0].valid) << z;
      EXPECT_EQ(info.valid_samples[0], 16);
      const Eigen::Vector3d truth = s.surfaceAt(scene, uv);
      const double depth = (truth - s.X_RCl.translation()).norm();
      EXPECT_LT((raw.points[0].p_R - truth).norm(), 0.01 * depth)
          << "z " << z << " uv " << uv.transpose();
    }
  }
}

// Stereo sees the surface; a joint centre lies behind it. With surface_to_centre each
// keypoint moves away from the eye along its ray by its limb's depth (the nose by none),
// without it the surface point itself stays (the paper's).
TEST(MeasureSkeleton, SurfacePointsMoveBackAlongTheRayToTheJointCentre) {
  Rig s;
  t::Scene scene;
  scene.planes.push_back({t::inFront(1.0), Eigen::Vector3d(1.0, 0.2, -0.1).normalized()});
  const cv::Mat disp = analyticDisparity(s.rect, scene);
  const Eigen::Vector2d uv(170.0, 110.0);
  const Eigen::Vector3d surface = s.surfaceAt(scene, uv);
  const Eigen::Vector3d ray = (surface - s.X_RCl.translation()).normalized();
  for (Keypoint k : {Keypoint::kHead, Keypoint::kLeftHand, Keypoint::kRightShoulder}) {
    for (bool on : {true, false}) {
      st::Skeleton3DParams p;
      p.surface_to_centre = on;
      Skeleton3D raw;
      st::MeasureInfo info;
      st::measureSkeleton(s.rect, disp, oneKeypoint(k, uv), p, raw, info);
      const int i = static_cast<int>(k);
      ASSERT_TRUE(raw.points[i].valid);
      const double behind = on ? st::kSurfaceDepth[i] : 0.0;
      EXPECT_LT((raw.points[i].p_R - (surface + behind * ray)).norm(), 0.005)
          << ppsbed::core::kKeypointNames[i] << " " << on;
    }
  }
  EXPECT_EQ(st::kSurfaceDepth[static_cast<int>(Keypoint::kHead)], 0.0);
  EXPECT_NEAR(st::kSurfaceDepth[static_cast<int>(Keypoint::kLeftHand)], 0.03, 1e-12);
}

TEST(MeasureSkeleton, BoxFaceAndBackgroundEachGetTheirDepth) {
  Rig s(0.0, 4 * kDeg);
  t::Scene scene;
  scene.planes.push_back(t::wallAt(2.0));
  scene.boxes.push_back(t::boxAt(0.9, {0.1, 0.12, 0.12}));
  const cv::Mat disp = analyticDisparity(s.rect, scene);
  const Eigen::Vector3d face = t::inFront(0.9, 0.02, 0.36);
  const Eigen::Vector3d wall = t::inFront(2.0, 0.5, 0.2);
  Keypoints2D kp;
  kp.points[0] = {t::project(s.k, s.X_RCl, face), 1.0, true};
  kp.points[1] = {t::project(s.k, s.X_RCl, wall), 1.0, true};
  Skeleton3D raw;
  st::MeasureInfo info;
  st::Skeleton3DParams p;
  p.surface_to_centre = false;  // the truths here are the surfaces
  st::measureSkeleton(s.rect, disp, kp, p, raw, info);
  ASSERT_TRUE(raw.points[0].valid && raw.points[1].valid);
  EXPECT_LT((raw.points[0].p_R - face).norm(), 0.01 * 0.9);
  EXPECT_LT((raw.points[1].p_R - wall).norm(), 0.01 * 2.0);
  EXPECT_EQ(info.measured, 2);
}

// A window across the box's left edge: the paper's mean mixes box and wall; kFront keeps
// the box's face (the samples within band_m of the nearest); kMedian the surface most of
// the samples are on.
TEST(MeasureSkeleton, FrontSamplingKeepsTheNearSurfaceOfAWindowAcrossAnEdge) {
  Rig s(0.0, 4 * kDeg);
  t::Scene scene;
  scene.planes.push_back(t::wallAt(2.0));
  scene.boxes.push_back(t::boxAt(0.9, {0.1, 0.12, 0.12}));
  const cv::Mat disp = analyticDisparity(s.rect, scene);
  // The box's edge pixel on the row of the line of sight: the last box pixel going left.
  const Eigen::Vector2d centre = t::project(s.k, s.X_RCl, t::inFront(0.9, 0.0, 0.3468));
  const Eigen::Vector2d r = s.rect.rectifyLeftPixel(centre);
  const int row = static_cast<int>(std::lround(r.y()));
  int edge = static_cast<int>(std::lround(r.x()));
  const float box_d = disp.at<float>(row, edge);
  while (edge > 0 && disp.at<float>(row, edge - 1) > 0.9f * box_d) --edge;
  // Back to the original image: the keypoint whose rectified pixel is two pixels off the box,
  // so that one of the window's four sampled columns (offsets −3, −1, 1, 3) is on it.
  Eigen::Vector2d uv = centre;
  for (int i = 0; i < 20; ++i) uv += Eigen::Vector2d(edge - 2, row) - s.rect.rectifyLeftPixel(uv);
  const auto depth = [&](st::WindowSampling mode) {
    st::Skeleton3DParams p;
    p.sampling = mode;
    p.surface_to_centre = false;  // the surfaces' depths are compared
    Skeleton3D raw;
    st::MeasureInfo info;
    st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kLeftHand, uv), p, raw, info);
    EXPECT_TRUE(raw.points[5].valid);
    return (s.rect.X_RClRect().inverse() * raw.points[5].p_R).z();
  };
  const double box_z = s.rect.focalRect() * s.rect.baseline() / box_d;
  EXPECT_GT(depth(st::WindowSampling::kMean), box_z + 0.5);  // 3 of 4 columns on the wall
  EXPECT_NEAR(depth(st::WindowSampling::kFront), box_z, 0.01);
  EXPECT_GT(depth(st::WindowSampling::kMedian), 1.9);  // the wall, most of the window
}

// A hand 5 px from the left border at 0.3 m: its match (≈ 58 px of disparity) would be left
// of the right image, so it has no measurement there; it slides towards its elbow to the
// first window whose samples both eyes see.
TEST(MeasureSkeleton, AHandTheRightEyeCannotSeeSlidesTowardsItsElbow) {
  Rig s(0.0, 0.0);
  t::Scene scene;
  scene.planes.push_back(t::wallAt(0.3));
  const cv::Mat disp = analyticDisparity(s.rect, scene);
  Keypoints2D kp;
  kp.points[static_cast<int>(Keypoint::kLeftHand)] = {Eigen::Vector2d(5, 120), 1.0, true};
  kp.points[static_cast<int>(Keypoint::kLeftElbow)] = {Eigen::Vector2d(160, 120), 1.0, false};
  const double d = s.rect.focalRect() * s.rect.baseline() / 0.3;
  st::Skeleton3DParams p;
  p.surface_to_centre = false;  // the wall's depth is compared
  Skeleton3D raw;
  st::MeasureInfo info;
  st::measureSkeleton(s.rect, disp, kp, p, raw, info);
  const int hand = static_cast<int>(Keypoint::kLeftHand);
  ASSERT_TRUE(raw.points[hand].valid);
  EXPECT_TRUE(info.slid[hand]);
  // The first 4-px step whose rightmost samples (+3 px) match inside the right image.
  EXPECT_GE(info.uv_px[hand].x() + 3, d);
  EXPECT_LE(info.uv_px[hand].x() - 4 + 3, d + 1);
  EXPECT_NEAR((s.rect.X_RClRect().inverse() * raw.points[hand].p_R).z(), 0.3, 0.003);
  p.hand_slide = 0.0;  // the paper's: no measurement
  st::measureSkeleton(s.rect, disp, kp, p, raw, info);
  EXPECT_FALSE(raw.points[hand].valid);
}

TEST(MeasureSkeleton, ValidityRules) {
  Rig s;
  t::Scene scene;
  scene.planes.push_back(t::wallAt(1.0));
  cv::Mat disp = analyticDisparity(s.rect, scene);
  const Eigen::Vector2d uv(160, 120);
  const Eigen::Vector2d r = s.rect.rectifyLeftPixel(uv);
  const int uc = static_cast<int>(std::lround(r.x())), vc = static_cast<int>(std::lround(r.y()));
  // Half the window without disparity: the mean of the remaining (valid) samples.
  for (int y = vc - 3; y <= vc + 3; ++y)
    for (int x = uc - 3; x < uc; ++x) disp.at<float>(y, x) = st::kInvalidDisparity;
  Skeleton3D raw;
  st::MeasureInfo info;
  st::Skeleton3DParams p;
  st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kHead, uv), p, raw, info);
  EXPECT_EQ(info.valid_samples[0], 8);
  ASSERT_TRUE(raw.points[0].valid);
  EXPECT_LT((raw.points[0].p_R - s.surfaceAt(scene, uv)).norm(), 0.01);
  // Too few valid samples for the configured minimum.
  p.min_valid_samples = 9;
  st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kHead, uv), p, raw, info);
  EXPECT_FALSE(raw.points[0].valid);
  // Below min_confidence (0.1 by default): dropped before any lookup.
  st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kHead, uv, 0.05), {}, raw, info);
  EXPECT_FALSE(raw.points[0].valid);
  EXPECT_EQ(info.inputs, 0);
  // Depth beyond 5 m: invalid.
  t::Scene far;
  far.planes.push_back(t::wallAt(6.0));
  const cv::Mat disp_far = analyticDisparity(s.rect, far);
  st::measureSkeleton(s.rect, disp_far, oneKeypoint(Keypoint::kHead, uv), {}, raw, info);
  EXPECT_FALSE(raw.points[0].valid);
  EXPECT_EQ(info.valid_samples[0], 0);
  // Outside the image: invalid, no crash.
  st::measureSkeleton(s.rect, disp, oneKeypoint(Keypoint::kHead, {-500, 120}), {}, raw, info);
  EXPECT_FALSE(raw.points[0].valid);
  EXPECT_TRUE(raw.points[0].p_R.allFinite());
}

namespace {
Skeleton3D measured(double t, const Eigen::Vector3d& p, int k = 0) {
  Skeleton3D s;
  s.t = t;
  s.points[k] = {p, true};
  return s;
}
}  // namespace

TEST(SkeletonFilter, MedianRemovesASingleFrameSpike) {
  st::Skeleton3DParams p;                                // median window 9
  p.temporal = st::Skeleton3DParams::Temporal::kMedian;  // the paper's
  st::SkeletonFilter f(p);
  Skeleton3D out;
  std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
  const Eigen::Vector3d base(-1.0, 0.1, 0.3);
  for (int i = 0; i < 30; ++i) {
    const bool spike = i == 15;
    f.update(measured(i / 30.0, spike ? Eigen::Vector3d(0, 0, 0)
                                      : base + Eigen::Vector3d(0, 0, 1e-4 * (i % 3))),
             out, status);
    EXPECT_EQ(status[0], st::KeypointStatus::kMeasured);
    if (i >= 1) {
      EXPECT_LT((out.points[0].p_R - base).norm(), 2.5e-4) << i;
    }
  }
}

TEST(SkeletonFilter, MedianOfAStepFollowsAfterHalfTheWindow) {
  st::Skeleton3DParams p;
  p.median_window = 5;
  p.temporal = st::Skeleton3DParams::Temporal::kMedian;  // the paper's
  st::SkeletonFilter f(p);
  Skeleton3D out;
  std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
  for (int i = 0; i < 5; ++i) f.update(measured(i * 0.03, Eigen::Vector3d(0, 0, 0)), out, status);
  f.update(measured(0.15, Eigen::Vector3d(1, 1, 1)), out, status);
  f.update(measured(0.18, Eigen::Vector3d(1, 1, 1)), out, status);
  EXPECT_EQ(out.points[0].p_R, Eigen::Vector3d::Zero());  // 2 of 5 new
  f.update(measured(0.21, Eigen::Vector3d(1, 1, 1)), out, status);
  EXPECT_EQ(out.points[0].p_R, Eigen::Vector3d::Ones());  // 3 of 5 new
}

// A keypoint moving at 0.5 m/s with one frame on the background: the paper's median trails it
// by half the window (4 frames, 6.7 cm); the Theil-Sen filter follows the line itself (every
// slope but those with the outlier is the true one) and outvotes the outlier.
TEST(SkeletonFilter, TheilSenFollowsSteadyMotionWithoutTheMediansLag) {
  const Eigen::Vector3d p0(-1.0, 0.1, 0.3), v(0.5, -0.1, 0.0);
  for (auto temporal :
       {st::Skeleton3DParams::Temporal::kMedian, st::Skeleton3DParams::Temporal::kTheilSen}) {
    st::Skeleton3DParams p;  // window 9
    p.temporal = temporal;
    st::SkeletonFilter f(p);
    Skeleton3D out;
    std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
    for (int i = 0; i < 20; ++i) {
      const double t = i / 30.0;
      const Eigen::Vector3d truth = p0 + v * t;
      f.update(measured(t, i == 14 ? Eigen::Vector3d(-3.0, 0.0, 0.0) : truth), out, status);
      if (i < 9) continue;
      const double err = (out.points[0].p_R - truth).norm();
      if (temporal == st::Skeleton3DParams::Temporal::kTheilSen) {
        EXPECT_LT(err, 1e-9) << i;
      } else if (i < 14 || i > 14 + 8) {
        EXPECT_NEAR(err, 4.0 / 30.0 * v.norm(), 1e-9) << i;
      }
    }
  }
}

// A default filter, its output and statuses.
struct FilterRun {
  st::SkeletonFilter f{st::Skeleton3DParams{}};
  Skeleton3D out;
  std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
};

TEST(SkeletonFilter, LostKeypointHeldForHoldTimeThenDroppedNeverAtOrigin) {
  FilterRun r;
  auto& [f, out, status] = r;
  const Eigen::Vector3d pos(-0.9, -0.2, 0.4);
  for (int i = 0; i < 10; ++i) f.update(measured(i * 0.03, pos), out, status);
  const double t_last = 9 * 0.03;
  double t = t_last;
  for (int i = 1; i <= 10; ++i) {
    t = t_last + i * 0.03;
    Skeleton3D none;
    none.t = t;
    f.update(none, out, status);
    if (t - t_last <= 0.2 + 1e-12) {
      EXPECT_EQ(status[0], st::KeypointStatus::kHeld) << t - t_last;
      ASSERT_TRUE(out.points[0].valid);
      EXPECT_EQ(out.points[0].p_R, pos);
    } else {
      EXPECT_EQ(status[0], st::KeypointStatus::kLost) << t - t_last;
      EXPECT_FALSE(out.points[0].valid);
    }
  }
  // Reacquired far away: the stale history is gone, the new position comes at once.
  const Eigen::Vector3d moved(-0.5, 0.3, 0.2);
  f.update(measured(t + 0.03, moved), out, status);
  EXPECT_EQ(out.points[0].p_R, moved);
  // Unseen keypoints are invalid from the start.
  EXPECT_FALSE(out.points[5].valid);
  EXPECT_EQ(status[5], st::KeypointStatus::kLost);
}

// A released keypoint (its hold ended by the plausibility stage) is lost at once, not held;
// the others keep their hold, and a measurement after the release starts a new track.
TEST(SkeletonFilter, AReleasedKeypointIsLostAtOnceOthersKeepTheirHold) {
  FilterRun r;
  auto& [f, out, status] = r;
  const Eigen::Vector3d pos(-0.9, -0.2, 0.4);
  for (int i = 0; i < 10; ++i) {
    Skeleton3D m = measured(i * 0.03, pos);
    m.points[1] = m.points[0];
    f.update(m, out, status);
  }
  f.release(0);
  Skeleton3D none;
  none.t = 0.30;
  f.update(none, out, status);
  EXPECT_EQ(status[0], st::KeypointStatus::kLost);
  EXPECT_FALSE(out.points[0].valid);
  EXPECT_EQ(status[1], st::KeypointStatus::kHeld);
  EXPECT_EQ(out.points[1].p_R, pos);
  none.t = 0.33;  // the release was for one update: keypoint 1 still held, 0 still lost
  f.update(none, out, status);
  EXPECT_EQ(status[0], st::KeypointStatus::kLost);
  EXPECT_EQ(status[1], st::KeypointStatus::kHeld);
  const Eigen::Vector3d moved(-0.5, 0.3, 0.2);
  f.update(measured(0.36, moved), out, status);
  EXPECT_EQ(status[0], st::KeypointStatus::kMeasured);
  EXPECT_EQ(out.points[0].p_R, moved);
}

TEST(MakeObstacles, OnePerValidChosenPartWithItsValence) {
  st::Skeleton3DParams p;
  p.valence[static_cast<int>(Keypoint::kHead)] = 1.0;
  p.valence[static_cast<int>(Keypoint::kLeftHand)] = -0.5;
  p.obstacle_part.fill(false);
  p.obstacle_part[static_cast<int>(Keypoint::kHead)] = true;
  p.obstacle_part[static_cast<int>(Keypoint::kLeftHand)] = true;
  p.obstacle_part[static_cast<int>(Keypoint::kRightHand)] = true;
  Skeleton3D s;
  s.t = 1.5;
  s.points[static_cast<int>(Keypoint::kHead)] = {Eigen::Vector3d(-1, 0, 0.5), true};
  s.points[static_cast<int>(Keypoint::kLeftHand)] = {Eigen::Vector3d(-0.5, -0.2, 0.1), true};
  s.points[static_cast<int>(Keypoint::kLeftKnee)] = {Eigen::Vector3d(-1, 0, -0.3),
                                                     true};  // not chosen
  ppsbed::core::Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  st::makeObstacles(s, p, obs);
  ASSERT_EQ(obs.items.size(), 2u);  // r_hand is chosen but invalid
  EXPECT_EQ(obs.t, 1.5);
  EXPECT_EQ(obs.items[0].part, Keypoint::kHead);
  EXPECT_EQ(obs.items[0].valence, 1.0);
  EXPECT_EQ(obs.items[0].radius, 0.035);
  EXPECT_EQ(obs.items[1].part, Keypoint::kLeftHand);
  EXPECT_EQ(obs.items[1].valence, -0.5);
  EXPECT_EQ(obs.items[1].p_R, Eigen::Vector3d(-0.5, -0.2, 0.1));
}

// The per-frame skeleton stage (measure, limbs, filter, obstacles) allocates nothing once
// its outputs are sized.
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace
void* operator new(std::size_t n) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST(SkeletonStage, NoAllocationPerFrame) {
  Rig s;
  t::Scene scene;
  scene.planes.push_back(t::wallAt(1.0));
  const cv::Mat disp = analyticDisparity(s.rect, scene);
  Keypoints2D kp;
  for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k)
    kp.points[k] = {Eigen::Vector2d(100 + 10 * k, 60 + 8 * k), 1.0, true};
  st::Skeleton3DParams p;
  p.limbs.enabled = true;
  st::SkeletonFilter filter(p);
  st::PlausibilityGate gate(st::PlausibilityParams{});
  st::PlausibilityCounts counts;
  Skeleton3D raw, out;
  st::MeasureInfo info;
  std::array<bool, ppsbed::core::kNumKeypoints> corrected;
  std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
  ppsbed::core::Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 30; ++i) {
    kp.t = i / 30.0;
    p.sampling = static_cast<st::WindowSampling>(i % 3);
    st::measureSkeleton(s.rect, disp, kp, p, raw, info);
    gate.apply(kp, s.rect, disp, raw, counts);
    st::applyLimbConstraints(raw.points, p.limbs, corrected);
    filter.update(raw, out, status);
    st::makeObstacles(out, p, obs);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(info.measured, ppsbed::core::kNumKeypoints);
  // Keypoints strewn over a wall are no body: the plausibility stage drops some, the filter
  // holds the rest.
  EXPECT_GT(counts.total(), 0);
  EXPECT_GT(obs.items.size(), 0u);
}
