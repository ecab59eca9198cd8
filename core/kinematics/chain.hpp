#pragma once
// A serial chain of revolute joints from a base frame B to a tip frame T, cut from a
// RobotModel (e.g. root → l_hand_ee, root → l_forearm_skin, root → l_eye_camera).
//
// Model / state split: ChainModel is constant; ChainState holds the configuration and
// everything forwardKinematics() fills. q is the chain's own joint vector (n entries, from
// base to tip), in rad, with the robot's joint values (q = 0 is the DH table's q = 0).
//
//   X_BT(q) = X_B0 · R(a_0, q_0) · X_01 · R(a_1, q_1) · … · R(a_{n−1}, q_{n−1}) · X_{n−1,T}
//
// Jacobians are geometric: rows 0–2 the linear velocity of the point, rows 3–5 the angular
// velocity of the link, both expressed in B; column j is joint j.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/kinematics/robot_model.hpp"

namespace ppsbed::core::kinematics {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct ChainModel {
  std::string base_frame, tip_frame;
  std::vector<std::string> joint_names;   // n revolute joints, base to tip
  std::vector<int> robot_position_index;  // each joint's index in the robot's full q
  // X_prev_joint[j]: joint j's frame (at q_j = 0) in the frame after joint j−1 (or B for j=0).
  std::vector<Eigen::Isometry3d> X_prev_joint;
  std::vector<Eigen::Vector3d> axis;  // joint axis in its own joint frame (unit)
  Eigen::Isometry3d X_last_tip =
      Eigen::Isometry3d::Identity();  // T in the frame after the last joint
  Eigen::VectorXd lower, upper;       // rad
  Eigen::VectorXd velocity_limit;     // rad/s

  int size() const { return static_cast<int>(joint_names.size()); }
};

// Builds the chain from `base` to `tip` (both link or frame names; `base` must be an
// ancestor of `tip`). Throws ModelError naming the frames if there is no such chain.
ChainModel makeChain(const RobotModel& robot, const std::string& base, const std::string& tip);

struct ChainState {
  Eigen::VectorXd q;                    // n, rad; set by forwardKinematics
  std::vector<Eigen::Isometry3d> X_BJ;  // n: frame after joint j (rotated by q_j), in B
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();  // tip frame in B

  explicit ChainState(const ChainModel& chain)
      : q(Eigen::VectorXd::Zero(chain.size())), X_BJ(chain.size()) {}
  ChainState() = default;
};

// Fills state.q, state.X_BJ, state.X_BT. Allocates nothing once the state is sized.
void forwardKinematics(const ChainModel& chain, ChainState& state, const Eigen::VectorXd& q);

// Geometric Jacobian of a point P (p_BP, in B) rigidly attached to the link moved by
// joint `last_joint` (0-based; joints after it get zero columns). Writes 6 × n into J.
// Call after forwardKinematics. last_joint = n−1 means the tip link.
void pointJacobian(const ChainModel& chain, const ChainState& state, const Eigen::Vector3d& p_BP,
                   int last_joint, Matrix6Xd& J);

// Jacobian of the tip frame's origin (last_joint = n−1, P = origin of T).
void tipJacobian(const ChainModel& chain, const ChainState& state, Matrix6Xd& J);

// Extracts the chain's joint values from a full robot configuration.
Eigen::VectorXd chainPositions(const ChainModel& chain, const Eigen::VectorXd& q_robot);

}  // namespace ppsbed::core::kinematics
