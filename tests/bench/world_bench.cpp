// One 1 kHz physics step of the iCub world (23 position-direct joints, gravity on).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "sim/world/robot_world.hpp"

namespace kin = ppsbed::core::kinematics;
namespace {

kin::RobotModel icub() {
  return kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
}

void stepWhileTimed(benchmark::State& state, ppsbed::sim::world::RobotWorld& world) {
  for (auto _ : state) world.step();
  if (!world.jointPositions().allFinite()) state.SkipWithError("non-finite state");
}

// A world in which only the joints of `moving_deg` move, reset to those angles (deg); the
// rest is locked at 0.
std::unique_ptr<ppsbed::sim::world::RobotWorld> movingOnly(
    const kin::RobotModel& m, const std::map<std::string, double>& moving_deg,
    ppsbed::sim::world::WorldParams p = {}) {
  for (const auto& name : m.positionNames())
    if (!moving_deg.count(name)) p.locked_joints[name] = 0.0;
  auto world = std::make_unique<ppsbed::sim::world::RobotWorld>(m, p);
  Eigen::VectorXd q = world->jointPositions();
  for (const auto& [name, deg] : moving_deg)
    q[m.joints[m.jointIndex(name)].movable_index] = deg * M_PI / 180;
  world->resetJointPositions(q);
  return world;
}

const std::map<std::string, double> kArmStartDeg{
    {"l_shoulder_pitch", -27.8}, {"l_shoulder_roll", 24.9}, {"l_shoulder_yaw", -1.8},
    {"l_elbow", 77.5},           {"l_wrist_prosup", -16.3}, {"l_wrist_pitch", 6.5},
    {"l_wrist_yaw", 21.7}};

}  // namespace

static void BM_IcubPhysicsStep(benchmark::State& state) {
  const kin::RobotModel m = icub();
  ppsbed::sim::world::RobotWorld world(m);
  Eigen::VectorXd t = world.jointPositions();
  t[m.joints[m.jointIndex("l_elbow")].movable_index] = 1.0;
  world.setPositionTargets(t);
  stepWhileTimed(state, world);
}
BENCHMARK(BM_IcubPhysicsStep);

// The runner's case: only the 7 left-arm joints move, the rest are locked.
static void BM_IcubPhysicsStepArmOnly(benchmark::State& state) {
  const kin::RobotModel m = icub();
  ppsbed::sim::world::WorldParams p;
  for (const auto& name : m.positionNames())
    if (name.rfind("l_", 0) != 0 || name == "l_eye_pan") p.locked_joints[name] = 0.0;
  p.locked_joints["r_elbow"] = 0.5;
  ppsbed::sim::world::RobotWorld world(m, p);
  Eigen::VectorXd t = world.jointPositions();
  t[m.joints[m.jointIndex("l_elbow")].movable_index] = 1.0;
  world.setPositionTargets(t);
  stepWhileTimed(state, world);
}
BENCHMARK(BM_IcubPhysicsStepArmOnly);

// The runner's case in the middle of the joint ranges (static_reach's start), away from the
// joint limits.
static void BM_IcubPhysicsStepArmOnlyMidRange(benchmark::State& state) {
  const kin::RobotModel m = icub();
  auto world = movingOnly(m, kArmStartDeg);
  Eigen::VectorXd q = world->jointPositions();
  q[m.joints[m.jointIndex("l_elbow")].movable_index] += 0.2;
  world->setPositionTargets(q);
  stepWhileTimed(state, *world);
}
BENCHMARK(BM_IcubPhysicsStepArmOnlyMidRange);

// The circle scenario's case: the torso and the left arm (10 joints) follow a 50 Hz stream
// of position targets (slow sines). Arg 1 = with the servo shortcut, 0 = Bullet solves every
// step; the counter is the fraction of steps the shortcut took.
static void BM_IcubPhysicsStepTorsoArmTracking(benchmark::State& state) {
  const kin::RobotModel m = icub();
  ppsbed::sim::world::WorldParams p;
  p.servo_shortcut = state.range(0) != 0;
  std::map<std::string, double> moving_deg = kArmStartDeg;
  for (const char* torso : {"torso_pitch", "torso_roll", "torso_yaw"}) moving_deg[torso] = 0.0;
  auto world_ptr = movingOnly(m, moving_deg, p);
  ppsbed::sim::world::RobotWorld& world = *world_ptr;
  const Eigen::VectorXd q0 = world.jointPositions();
  Eigen::VectorXd target = q0;
  long step = 0;
  for (auto _ : state) {
    if (step % 20 == 0) {
      const double t = 0.001 * step;
      for (const auto& [name, unused] : moving_deg) {
        const int k = m.joints[m.jointIndex(name)].movable_index;
        target[k] = q0[k] + 0.1 * std::sin(2 * M_PI * 0.27 * t + k);
      }
      world.setPositionTargets(target);
    }
    world.step();
    ++step;
  }
  if (!world.jointPositions().allFinite()) state.SkipWithError("non-finite state");
  const auto& c = world.stepCounts();
  state.counters["shortcut_fraction"] =
      static_cast<double>(c.shortcut) / std::max(1L, c.shortcut + c.solved);
}
BENCHMARK(BM_IcubPhysicsStepTorsoArmTracking)->Arg(0)->Arg(1);
