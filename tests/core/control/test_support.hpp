#pragma once
// Shared helpers of the control tests: the iCub model, random configurations and PPS
// readings with fixed seeds.
#include <random>

#include "core/control/controller.hpp"
#include "core/kinematics/robot_model.hpp"

namespace ppsbed::core::control::testing {

// Sanitizer builds run fewer random trials (the full counts run in the normal build).
#if defined(__SANITIZE_ADDRESS__) || defined(PPSBED_SANITIZE)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

inline const kinematics::RobotModel& icub() {
  static const kinematics::RobotModel robot =
      kinematics::loadUrdfFile(PPSBED_SOURCE_DIR "/models/icub/icub_upper_body.urdf");
  return robot;
}

// True when the shoulder (pitch, roll, yaw) of chain configuration q satisfies the cables.
inline bool cablesOk(const Eigen::VectorXd& q) {
  const CableConstraints c = shoulderCableConstraints();
  const Eigen::Vector3d v = c.C * q.segment<3>(3);
  return (v.array() >= c.lo.array() - 1e-9).all() && (v.array() <= c.hi.array() + 1e-9).all();
}

// A random chain configuration inside the controller's limits (torso entries random only
// when `torso`), satisfying the shoulder cable constraints.
inline Eigen::VectorXd randomConfiguration(const ReachingController& c, std::mt19937& rng,
                                           bool torso) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kChainJoints);
  for (;;) {
    for (int k = torso ? 0 : 3; k < kChainJoints; ++k) {
      std::uniform_real_distribution<double> u(c.lowerLimits()[k], c.upperLimits()[k]);
      q[k] = u(rng);
    }
    if (!torso) q.head<3>() = Eigen::Vector3d::Zero().cwiseMax(c.lowerLimits().head<3>());
    if (cablesOk(q)) return q;
  }
}

// Moves q onto (within 0.02 rad inside) a random side of a random shoulder cable constraint,
// solving for one shoulder joint; keeps q unchanged when that leaves the joint limits.
inline void nearCableBoundary(const ReachingController& c, std::mt19937& rng, Eigen::VectorXd& q) {
  const CableConstraints cab = shoulderCableConstraints();
  std::uniform_int_distribution<int> pick(0, 5);
  std::uniform_real_distribution<double> inside(0.0, 0.02);
  for (int tries = 0; tries < 20; ++tries) {
    const int row = pick(rng) / 2;
    const bool upper = pick(rng) % 2 == 1;
    const double bound = upper ? cab.hi[row] : cab.lo[row];
    if (!std::isfinite(bound)) continue;
    const int free_joint = row == 0 ? 1 : 2;  // roll for row 0, yaw otherwise (0-based in shoulder)
    Eigen::VectorXd trial = q;
    const double coeff = cab.C(row, free_joint);
    const double target = bound + (upper ? -1.0 : 1.0) * inside(rng);
    const double rest = cab.C.row(row).dot(trial.segment<3>(3)) - coeff * trial[3 + free_joint];
    trial[3 + free_joint] = (target - rest) / coeff;
    const int k = 3 + free_joint;
    if (trial[k] < c.lowerLimits()[k] || trial[k] > c.upperLimits()[k] || !cablesOk(trial))
      continue;
    q = trial;
    return;
  }
}

inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

}  // namespace ppsbed::core::control::testing
