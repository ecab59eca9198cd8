// One 1 kHz physics step of the iCub world (23 position-direct joints, gravity on).
#include <benchmark/benchmark.h>

#include "sim/world/robot_world.hpp"

namespace kin = ppsbed::core::kinematics;

static void BM_IcubPhysicsStep(benchmark::State& state) {
  const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  ppsbed::sim::world::RobotWorld world(m);
  Eigen::VectorXd t = world.jointPositions();
  t[m.joints[m.jointIndex("l_elbow")].movable_index] = 1.0;
  world.setPositionTargets(t);
  for (auto _ : state) world.step();
  if (!world.jointPositions().allFinite()) state.SkipWithError("non-finite state");
}
BENCHMARK(BM_IcubPhysicsStep);

// The runner's case: only the 7 left-arm joints move, the rest are locked.
static void BM_IcubPhysicsStepArmOnly(benchmark::State& state) {
  const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  ppsbed::sim::world::WorldParams p;
  for (const auto& name : m.positionNames())
    if (name.rfind("l_", 0) != 0 || name == "l_eye_pan") p.locked_joints[name] = 0.0;
  p.locked_joints["r_elbow"] = 0.5;
  p.locked_joints["l_eye_pan"] = 0.0;
  ppsbed::sim::world::RobotWorld world(m, p);
  Eigen::VectorXd t = world.jointPositions();
  t[m.joints[m.jointIndex("l_elbow")].movable_index] = 1.0;
  world.setPositionTargets(t);
  for (auto _ : state) world.step();
  if (!world.jointPositions().allFinite()) state.SkipWithError("non-finite state");
}
BENCHMARK(BM_IcubPhysicsStepArmOnly);
