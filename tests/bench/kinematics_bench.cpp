// FK + Jacobian of the left arm chain (10 joints with the torso).
#include <benchmark/benchmark.h>

#include "core/kinematics/chain.hpp"

namespace kin = ppsbed::core::kinematics;

static void BM_ArmFkAndJacobian(benchmark::State& state) {
  const kin::RobotModel m =
      kin::loadUrdfFile(std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf");
  const kin::ChainModel c = kin::makeChain(m, "root_link", "l_hand_ee");
  kin::ChainState st(c);
  kin::Matrix6Xd J(6, c.size());
  Eigen::VectorXd q = Eigen::VectorXd::Constant(c.size(), 0.3);
  for (auto _ : state) {
    q[4] += 1e-9;
    kin::forwardKinematics(c, st, q);
    kin::tipJacobian(c, st, J);
    benchmark::DoNotOptimize(J.data());
  }
  if (!J.allFinite()) state.SkipWithError("non-finite Jacobian");
}
BENCHMARK(BM_ArmFkAndJacobian);
