// One PPS update (updatePps) for the committed layout (58 taxels) and 1, 4 or 13 obstacles
// (the paper's 13 keypoints), in two scenes: obstacles scattered over the workspace
// (most pairs outside the fields) and obstacles near the arms (most pairs inside).
// Counters: s_per_pair = time per taxel–obstacle pair; inside = fraction of pairs whose
// obstacle is in the field (sanity check of the scene).
// Run: bench_pps --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "core/pps/pps.hpp"
#include "core/pps/receptive_field.hpp"

namespace pps = ppsbed::core::pps;
using ppsbed::core::kNumSkinParts;

namespace {

// Skin frames roughly where the arms are when reaching in front of the robot (root frame).
std::array<Eigen::Isometry3d, kNumSkinParts> skinPoses() {
  std::array<Eigen::Isometry3d, kNumSkinParts> X;
  const Eigen::Vector3d origin[kNumSkinParts] = {
      {-0.15, -0.20, 0.05}, {-0.28, -0.18, 0.05}, {-0.15, 0.20, 0.05}, {-0.28, 0.18, 0.05}};
  for (int s = 0; s < kNumSkinParts; ++s) {
    X[s] = Eigen::Isometry3d::Identity();
    X[s].linear() =
        Eigen::AngleAxisd(0.4 * s + 0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    X[s].translation() = origin[s];
  }
  return X;
}

ppsbed::core::Obstacles scene(int n, bool near,
                              const std::array<Eigen::Isometry3d, kNumSkinParts>& X) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ppsbed::core::Obstacles obs;
  obs.items.reserve(ppsbed::core::kNumKeypoints);
  for (int k = 0; k < n; ++k) {
    ppsbed::core::Obstacle o;
    o.part = static_cast<ppsbed::core::Keypoint>(k % ppsbed::core::kNumKeypoints);
    const Eigen::Vector3d jitter(u(rng), u(rng), u(rng));
    o.p_R =
        near ? Eigen::Vector3d(X[k % kNumSkinParts].translation() + 0.15 * jitter)
             : Eigen::Vector3d(-0.5 + 0.5 * jitter.x(), 0.6 * jitter.y(), 0.2 + 0.6 * jitter.z());
    o.valence = 0.5 * u(rng);
    obs.items.push_back(o);
  }
  return obs;
}

void BM_PpsUpdate(benchmark::State& state) {
  static const pps::PpsModel model = pps::loadPpsModel();
  const int n_obstacles = static_cast<int>(state.range(0));
  const bool near = state.range(1) != 0;
  pps::PpsState st(model);
  ppsbed::core::PpsReading out;
  const auto X = skinPoses();
  const auto obs = scene(n_obstacles, near, X);
  for (auto _ : state) {
    pps::updatePps(model, st, X, obs, out);
    benchmark::DoNotOptimize(out.parts.data());
    benchmark::ClobberMemory();
  }
  // Sanity check and the fraction of pairs inside a field (counted outside the timing).
  int inside = 0;
  for (int t = 0; t < model.numTaxels(); ++t)
    for (const auto& o : obs.items)
      inside +=
          pps::fieldInput(model.profile.field, st.p_RT[t], st.n_RT[t], o.p_R, o.radius).inside;
  for (double a : st.activation)
    if (!(a >= 0.0 && a <= 2.0)) state.SkipWithError("activation out of [0, 2]");
  const double pairs = static_cast<double>(model.numTaxels()) * n_obstacles;
  state.counters["pairs"] = pairs;
  state.counters["inside"] = inside / pairs;
  state.counters["s_per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_PpsUpdate)
    ->ArgNames({"obstacles", "near"})
    ->ArgsProduct({{1, 4, 13}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
