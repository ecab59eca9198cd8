#pragma once
// Random QPs of the controller's shape, for benchmarks and solver comparisons: the problem
// ReachingController::step() builds at a random configuration inside the limits (torso
// roll 0), a target 5 cm (σ per axis) from the hand, and with probability ½ a forearm-like
// control point (a_PPS ∈ [0.2, 1], 8 cm from the hand, random normal). Only problems the
// active-set solver finds feasible are kept. Deterministic for a given seed.
#include <cstdint>
#include <vector>

#include "core/control/qp.hpp"
#include "core/kinematics/robot_model.hpp"

namespace ppsbed::core::control {

// `joints`: 7 (arm) or 10 (with the torso). Throws ControlError for another value.
std::vector<QpProblem> sampleControllerProblems(const kinematics::RobotModel& robot, int joints,
                                                int count, std::uint32_t seed);

}  // namespace ppsbed::core::control
