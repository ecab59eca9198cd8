// Per control period: motion + skinning + collider update + clearance queries for the
// default mannequin (MakeHuman, 15.6k vertices) and the iCub upper body (URDF collision
// shapes); and the clearance queries alone as the number of robot shapes grows.
// (Skinning alone: tests/bench/human_bench.cpp.)
#include <benchmark/benchmark.h>

#include <random>

#include "core/kinematics/robot_model.hpp"
#include "sim/clearance/clearance.hpp"
#include "sim/human/dofs.hpp"
#include "sim/human/mannequin.hpp"
#include "sim/human/motion.hpp"

namespace {

using namespace ppsbed;

struct Fixture {
  core::kinematics::RobotModel robot = core::kinematics::loadUrdfFile(
      std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  std::vector<Eigen::Isometry3d> X_WL;
  std::vector<sim::human::HumanPose> poses;
  Fixture() {
    std::vector<Eigen::Isometry3d> X_RL;
    core::kinematics::linkPoses(robot, Eigen::VectorXd::Zero(robot.numPositions()), X_RL);
    for (const auto& X : X_RL) X_WL.push_back(sim::human::defaultX_WR() * X);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int i = 0; i < 64; ++i) {
      std::vector<double> a(sim::human::dofTable().size());
      for (auto& x : a) x = u(rng);
      sim::human::HumanPose p;
      sim::human::dofsToRotations(a, p.q);
      p.X_WH.translation() = Eigen::Vector3d(-0.45, 0, 0);
      poses.push_back(p);
    }
  }
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_ClearanceQueries(benchmark::State& state) {
  auto& f = fixture();
  auto shapes = sim::clearance::robotShapes(f.robot);
  shapes.resize(std::min<std::size_t>(shapes.size(), static_cast<std::size_t>(state.range(0))));
  sim::clearance::ClearanceProbe probe(shapes);
  sim::human::Mannequin m = sim::human::Mannequin::procedural(1.75);
  m.setPose(f.poses[0]);
  double t = 0;
  for (auto _ : state) {
    probe.update(t += 0.02, f.X_WL, m.capsules_W());
    benchmark::DoNotOptimize(probe.minimum().distance);
  }
  state.counters["pairs"] = static_cast<double>(shapes.size() * ppsbed::core::kNumHumanParts);
}
BENCHMARK(BM_ClearanceQueries)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);

// One control period with the default mannequin: motion, skinning, colliders, clearance.
void BM_ControlPeriod(benchmark::State& state) {
  auto& f = fixture();
  sim::human::Mannequin m = sim::human::Mannequin::load({});
  sim::clearance::ClearanceProbe probe(f.robot);
  const auto schema = core::config::Map({{"human", sim::human::humanSchema()}});
  const YAML::Node h = core::config::resolve(*schema, YAML::Load(R"(
human:
  position: [-0.5, 0, 0]
  targets:
    - {part: l_hand, frame: root, p: [-0.3, 0.15, 0.4], t_arrive: 2.0, hold: 1.0}
)"),
                                             "bench")["human"];
  const auto motion =
      sim::human::makeMotion(h, m.skeleton(), "bench", "", sim::human::defaultX_WR());
  sim::human::HumanPose pose;
  double t = 0;
  for (auto _ : state) {
    t = t > 4.0 ? 0.0 : t + 0.02;
    motion->poseAt(t, pose);
    m.setPose(pose);
    probe.update(t, f.X_WL, m.capsules_W());
    benchmark::DoNotOptimize(probe.minimum().distance);
  }
  state.counters["robot_shapes"] = static_cast<double>(probe.shapes().size());
}
BENCHMARK(BM_ControlPeriod)->Unit(benchmark::kMicrosecond);

}  // namespace
