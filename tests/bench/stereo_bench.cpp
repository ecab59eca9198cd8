// Per-frame cost of the stereo stage at 320 × 240: rectification (cached maps and
// recomputed), SGBM (default and variants), skeleton3D, and the whole pipeline, on an
// analytically rendered person stand-in at 1 m before a wall. Medians of 5 repetitions;
// "CPU" is the process CPU time (all OpenCV threads), "Time" the wall time.
//
// Measured on the 2-core development VM (Release, loaded by other builds): remap of the
// pair with cached maps 0.46 ms; recomputing the rectification + maps 0.63 ms; SGBM default
// (3-way + explicit LR check + padding) 32 ms, without the LR check 16 ms, plain
// cv::StereoSGBM 3-way 11.5 ms, 8-path SGBM 41 ms; skeleton3D (13 keypoints: windows, limbs,
// median, obstacles) 2.7 µs; whole stage 33.5 ms.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/kinematics/robot_model.hpp"
#include "core/perception/stereo/stereo_pipeline.hpp"
#include "tests/core/perception/stereo/synthetic_scene.hpp"

namespace st = ppsbed::core::stereo;
namespace t = ppsbed::test;

namespace {

struct Fixture {
  ppsbed::core::StereoFrame frame;
  ppsbed::core::Keypoints2D keypoints;
  Fixture() {
    t::Scene scene;
    scene.planes.push_back({Eigen::Vector3d(-2.5, 0, 0), Eigen::Vector3d::UnitX()});
    auto at = [](double z, double y, double up) { return Eigen::Vector3d(-0.0564 - z, y, up); };
    scene.spheres.push_back({at(1.0, 0.0, 0.45), 0.09});
    scene.spheres.push_back({at(0.85, 0.25, 0.05), 0.045});
    scene.spheres.push_back({at(0.9, -0.28, 0.1), 0.045});
    t::SceneBox torso;
    torso.X_RB.translation() = at(1.15, 0.0, 0.1);
    torso.half_extent = {0.1, 0.18, 0.25};
    scene.boxes.push_back(torso);
    Eigen::Isometry3d X_RCl, X_RCr;
    t::icubEyePoses(0.0, 2 * std::atan(0.034), 0.0, X_RCl, X_RCr);
    frame = t::renderStereo(scene, ppsbed::core::CameraIntrinsics{}, X_RCl, X_RCr);
    for (int k = 0; k < ppsbed::core::kNumKeypoints; ++k) {
      // 13 keypoints spread over the person (head, hands and torso points).
      const Eigen::Vector3d p = k == 0   ? at(1.0, 0.0, 0.45)
                                : k == 5 ? at(0.85, 0.25, 0.05)
                                : k == 6 ? at(0.9, -0.28, 0.1)
                                         : at(1.05, -0.15 + 0.03 * k, -0.1 + 0.03 * k);
      keypoints.points[k] = {t::project(frame.intrinsics, X_RCl, p), 0.9, true};
    }
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RectifyRemap(benchmark::State& state) {
  const auto& f = fixture();
  st::Rectifier rect;
  cv::Mat gl, gr, l, r;
  cv::cvtColor(f.frame.left, gl, cv::COLOR_BGR2GRAY);
  cv::cvtColor(f.frame.right, gr, cv::COLOR_BGR2GRAY);
  for (auto _ : state) {
    rect.update(f.frame.intrinsics, f.frame.X_RCl, f.frame.X_RCr);  // cached after the first
    rect.remap(gl, gr, l, r);
    benchmark::DoNotOptimize(l.data);
  }
}

void BM_RectifyRecompute(benchmark::State& state) {
  const auto& f = fixture();
  st::Rectifier rect;
  int i = 0;
  for (auto _ : state) {
    Eigen::Isometry3d X_RCl, X_RCr;
    t::icubEyePoses(0.0, 0.05 + 0.001 * (i++ % 2), 0.0, X_RCl, X_RCr);  // eyes moved
    rect.update(f.frame.intrinsics, X_RCl, X_RCr);
    benchmark::DoNotOptimize(rect.Q());
  }
  if (rect.recomputeCount() < static_cast<int>(state.iterations()))
    state.SkipWithError("maps were not recomputed every iteration");
}

// Arg 0: 0 3-way with the explicit LR check and padding, 1 the default (no explicit LR
// check), 2 no padding and no LR check (plain cv::StereoSGBM), 3 full 8-path SGBM (mode
// sgbm) with the defaults.
void BM_Sgbm(benchmark::State& state) {
  const auto& f = fixture();
  st::Rectifier rect;
  rect.update(f.frame.intrinsics, f.frame.X_RCl, f.frame.X_RCr);
  cv::Mat gl, gr, l, r, d;
  cv::cvtColor(f.frame.left, gl, cv::COLOR_BGR2GRAY);
  cv::cvtColor(f.frame.right, gr, cv::COLOR_BGR2GRAY);
  rect.remap(gl, gr, l, r);
  st::SgbmParams p;
  p.lr_check_px = state.range(0) == 0 ? 1.0 : 0.0;
  if (state.range(0) == 2) p.pad_left = false;
  if (state.range(0) == 3) {
    p = st::SgbmParams{};
    p.mode = "sgbm";
  }
  auto m = st::makeSgbmMatcher(p);
  for (auto _ : state) {
    m->compute(l, r, d);
    benchmark::DoNotOptimize(d.data);
  }
  const int valid = cv::countNonZero(d > 0.0f);
  if (valid < static_cast<int>(d.total() / 4)) state.SkipWithError("too few valid disparities");
}

// Arg 0: the paper's skeleton3D (window mean, limb rules); 1: the near-field stage (window
// median, the plausibility stage with the iCub's self model, no limb rules).
void BM_Skeleton3D(benchmark::State& state) {
  const auto& f = fixture();
  st::StereoParams params;
  const bool near = state.range(0) == 1;
  params.skeleton.sampling = near ? st::WindowSampling::kMedian : st::WindowSampling::kMean;
  params.skeleton.limbs.enabled = !near;
  params.skeleton.surface_to_centre = near;  // as perception.profile sets them
  params.skeleton.temporal =
      near ? st::Skeleton3DParams::Temporal::kTheilSen : st::Skeleton3DParams::Temporal::kMedian;
  st::PlausibilityGate gate(params.plausibility);
  st::PlausibilityCounts counts;
  const auto robot = ppsbed::core::kinematics::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) +
                                                            "/models/icub/icub_upper_body.urdf");
  st::SelfModel self(robot);
  std::vector<Eigen::Isometry3d> X_RL;
  ppsbed::core::kinematics::linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
  st::StereoPipeline pipe(params);
  ppsbed::core::Skeleton3D skel;
  ppsbed::core::Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  pipe.process(f.frame, f.keypoints, skel, obs);  // fills rectification and disparity
  st::SkeletonFilter filter(params.skeleton);
  ppsbed::core::Skeleton3D raw, out;
  st::MeasureInfo info;
  std::array<bool, ppsbed::core::kNumKeypoints> corrected;
  std::array<st::KeypointStatus, ppsbed::core::kNumKeypoints> status;
  double t_s = 0.0;
  ppsbed::core::Keypoints2D kp = f.keypoints;
  for (auto _ : state) {
    kp.t = (t_s += 1.0 / 30);
    st::measureSkeleton(pipe.rectifier(), pipe.disparity(), kp, params.skeleton, raw, info);
    if (near) {
      self.setPose(X_RL);
      gate.apply(kp, pipe.rectifier(), pipe.disparity(), raw, counts, &self);
    }
    st::applyLimbConstraints(raw.points, params.skeleton.limbs, corrected);
    filter.update(raw, out, status);
    st::makeObstacles(out, params.skeleton, obs);
    benchmark::DoNotOptimize(obs.items.data());
  }
  if (info.measured < 10) state.SkipWithError("too few keypoints measured");
}

// Arg: OpenCV threads (0 = OpenCV's default).
void BM_StereoPipeline(benchmark::State& state) {
  const auto& f = fixture();
  const int threads = cv::getNumThreads();
  if (state.range(0) > 0) cv::setNumThreads(static_cast<int>(state.range(0)));
  st::StereoPipeline pipe(st::StereoParams{});
  ppsbed::core::Skeleton3D skel;
  ppsbed::core::Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  ppsbed::core::StereoFrame frame = f.frame;
  ppsbed::core::Keypoints2D kp = f.keypoints;
  for (auto _ : state) {
    frame.t += 1.0 / 30;
    kp.t = frame.t;
    const auto r = pipe.process(frame, kp, skel, obs);
    if (r.status != st::FrameStatus::kOk) state.SkipWithError("pipeline status not ok");
    benchmark::DoNotOptimize(obs.items.data());
  }
  cv::setNumThreads(threads);
}

}  // namespace

#define PPSBED_STEREO_BENCH(b) \
  b->Repetitions(5)->ReportAggregatesOnly(true)->MeasureProcessCPUTime()->UseRealTime()
PPSBED_STEREO_BENCH(BENCHMARK(BM_RectifyRemap)->Unit(benchmark::kMillisecond));
PPSBED_STEREO_BENCH(BENCHMARK(BM_RectifyRecompute)->Unit(benchmark::kMillisecond));
PPSBED_STEREO_BENCH(BENCHMARK(BM_Sgbm)->DenseRange(0, 3)->Unit(benchmark::kMillisecond));
PPSBED_STEREO_BENCH(BENCHMARK(BM_Skeleton3D)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond));
PPSBED_STEREO_BENCH(BENCHMARK(BM_StereoPipeline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond));
