#include "core/kinematics/chain.hpp"

#include <algorithm>

namespace ppsbed::core::kinematics {

ChainModel makeChain(const RobotModel& robot, const std::string& base, const std::string& tip) {
  const int base_link = robot.linkIndex(base);
  const int tip_link = robot.linkIndex(tip);
  // Walk up from the tip to the base, collecting joints.
  std::vector<int> path;
  int link = tip_link;
  while (link != base_link) {
    const int j = robot.links[link].parent_joint;
    if (j < 0)
      throw ModelError(robot.source + ": no chain from '" + base + "' to '" + tip + "' ('" + base +
                       "' is not an ancestor of '" + tip + "')");
    path.push_back(j);
    link = robot.joints[j].parent_link;
  }
  std::reverse(path.begin(), path.end());

  ChainModel chain;
  chain.base_frame = base;
  chain.tip_frame = tip;
  Eigen::Isometry3d X_acc = Eigen::Isometry3d::Identity();  // fixed transforms since the last joint
  std::vector<double> lo, hi, vel;
  for (int j : path) {
    const Joint& joint = robot.joints[j];
    X_acc = X_acc * joint.X_PJ;
    if (joint.type == JointType::kRevolute) {
      chain.joint_names.push_back(joint.name);
      chain.robot_position_index.push_back(joint.movable_index);
      chain.X_prev_joint.push_back(X_acc);
      chain.axis.push_back(joint.axis_J);
      lo.push_back(joint.lower);
      hi.push_back(joint.upper);
      vel.push_back(joint.velocity_limit);
      X_acc = Eigen::Isometry3d::Identity();
    }
  }
  chain.X_last_tip = X_acc;
  const int n = chain.size();
  chain.lower = Eigen::Map<Eigen::VectorXd>(lo.data(), n);
  chain.upper = Eigen::Map<Eigen::VectorXd>(hi.data(), n);
  chain.velocity_limit = Eigen::Map<Eigen::VectorXd>(vel.data(), n);
  if (n == 0) {
    // A chain with no joint is still valid: X_BT is constant.
    chain.lower.resize(0);
  }
  return chain;
}

void forwardKinematics(const ChainModel& chain, ChainState& state, const Eigen::VectorXd& q) {
  const int n = chain.size();
  if (q.size() != n)
    throw std::invalid_argument("forwardKinematics: chain " + chain.base_frame + "->" +
                                chain.tip_frame + " has " + std::to_string(n) + " joints, q has " +
                                std::to_string(q.size()));
  if (state.q.size() != n) state.q.resize(n);
  if (static_cast<int>(state.X_BJ.size()) != n) state.X_BJ.resize(n);
  state.q = q;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int j = 0; j < n; ++j) {
    X = X * chain.X_prev_joint[j];
    X.linear() = X.linear() * Eigen::AngleAxisd(q[j], chain.axis[j]).toRotationMatrix();
    state.X_BJ[j] = X;
  }
  state.X_BT = X * chain.X_last_tip;
}

void pointJacobian(const ChainModel& chain, const ChainState& state, const Eigen::Vector3d& p_BP,
                   int last_joint, Matrix6Xd& J) {
  const int n = chain.size();
  if (J.cols() != n) J.resize(6, n);
  J.setZero();
  const int upto = std::min(last_joint, n - 1);
  for (int j = 0; j <= upto; ++j) {
    // The axis is the same before and after the joint's own rotation.
    const Eigen::Vector3d w_B = state.X_BJ[j].linear() * chain.axis[j];
    const Eigen::Vector3d p_BJ = state.X_BJ[j].translation();
    J.block<3, 1>(0, j) = w_B.cross(p_BP - p_BJ);
    J.block<3, 1>(3, j) = w_B;
  }
}

void tipJacobian(const ChainModel& chain, const ChainState& state, Matrix6Xd& J) {
  pointJacobian(chain, state, state.X_BT.translation(), chain.size() - 1, J);
}

Eigen::VectorXd chainPositions(const ChainModel& chain, const Eigen::VectorXd& q_robot) {
  Eigen::VectorXd q(chain.size());
  for (int j = 0; j < chain.size(); ++j) q[j] = q_robot[chain.robot_position_index[j]];
  return q;
}

}  // namespace ppsbed::core::kinematics
