#include "core/control/problem_samples.hpp"

#include <random>

#include "core/control/active_set_qp.hpp"
#include "core/control/controller.hpp"

namespace ppsbed::core::control {

std::vector<QpProblem> sampleControllerProblems(const kinematics::RobotModel& robot, int joints,
                                                int count, std::uint32_t seed) {
  if (joints != 7 && joints != 10)
    throw ControlError("controller problems: joints must be 7 or 10, got " +
                       std::to_string(joints));
  ControllerParams p;
  p.use_torso = joints == 10;
  p.filter = FilterMode::kNone;
  ReachingController c(robot, p);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  auto unit = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
  ActiveSetQpSolver check;
  QpSolution sol;
  std::vector<QpProblem> set;
  set.reserve(count);
  while (static_cast<int>(set.size()) < count) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(kChainJoints);
    for (int k = p.use_torso ? 0 : 3; k < kChainJoints; ++k)
      q[k] = c.lowerLimits()[k] + u01(rng) * (c.upperLimits()[k] - c.lowerLimits()[k]);
    q[1] = 0.0;
    c.reset(0.0, q);
    const Eigen::Vector3d p_RE = c.handPose(q).translation();
    c.setTarget(0.0, p_RE + 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    PpsReading pps;
    for (int i = 0; i < kNumSkinParts; ++i) pps.parts[i].part = static_cast<SkinPart>(i);
    if (u01(rng) < 0.5) {
      auto& r = pps.parts[static_cast<int>(p.arm == Arm::kLeft ? SkinPart::kLeftForearm
                                                               : SkinPart::kRightForearm)];
      r.a_pps = 0.2 + 0.8 * u01(rng);
      r.p_RC = p_RE + 0.08 * unit();
      r.n_RC = unit();
    }
    c.step(0.02, c.commandedPositions(), pps);
    if (check.solve(c.lastProblem(), VecN::Zero(joints), sol) == QpStatus::kOptimal)
      set.push_back(c.lastProblem());
  }
  return set;
}

}  // namespace ppsbed::core::control
