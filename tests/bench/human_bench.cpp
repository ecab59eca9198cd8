// Skinning of the mannequin per camera frame / control period, and the motion evaluation.
#include <benchmark/benchmark.h>

#include <random>

#include "sim/human/dofs.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"

namespace {

using namespace ppsbed::sim::human;

std::vector<HumanPose> randomPoses() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<HumanPose> poses;
  for (int i = 0; i < 64; ++i) {
    std::vector<double> a(dofTable().size());
    for (auto& x : a) x = u(rng);
    HumanPose p;
    dofsToRotations(a, p.q);
    poses.push_back(p);
  }
  return poses;
}

// Arg 0: MakeHuman (15,593 vertices), 1: procedural.
void BM_SetPose(benchmark::State& state) {
  Mannequin m = state.range(0) == 0 ? Mannequin::load({}) : Mannequin::procedural(1.75);
  const auto poses = randomPoses();
  std::size_t i = 0;
  for (auto _ : state) {
    m.setPose(poses[i++ % poses.size()]);
    benchmark::DoNotOptimize(m.mesh().positions.data());
  }
  state.SetLabel(state.range(0) == 0 ? "makehuman" : "procedural");
  state.counters["vertices"] = static_cast<double>(m.mesh().positions.size());
}
BENCHMARK(BM_SetPose)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_LoadMakeHuman(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Mannequin::load({}).mesh().positions.size());
}
BENCHMARK(BM_LoadMakeHuman)->Unit(benchmark::kMillisecond)->Iterations(3);

// Scripted motion with two IK targets active.
void BM_ScriptedPoseAt(benchmark::State& state) {
  const Mannequin m = Mannequin::procedural(1.75);
  const auto schema = ppsbed::core::config::Map({{"human", humanSchema()}});
  const YAML::Node h = ppsbed::core::config::resolve(*schema, YAML::Load(R"(
human:
  position: [-0.6, 0, 0]
  targets:
    - {part: l_hand, frame: root, p: [-0.3, 0.15, 0.4], t_arrive: 2.0, hold: 1.0}
    - {part: head, frame: root, p: [-0.4, 0.0, 0.8], t_arrive: 2.0, hold: 1.0}
)"),
                                                     "bench")["human"];
  const auto motion = makeMotion(h, m.skeleton(), "bench", "", defaultX_WR());
  HumanPose pose;
  double t = 0;
  for (auto _ : state) {
    t = t > 4.0 ? 0.0 : t + 0.02;
    motion->poseAt(t, pose);
    benchmark::DoNotOptimize(pose.q[0]);
  }
}
BENCHMARK(BM_ScriptedPoseAt)->Unit(benchmark::kMicrosecond);

}  // namespace
