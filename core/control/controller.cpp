#include "core/control/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/control/active_set_qp.hpp"
#include "core/control/avoidance.hpp"
#include "core/control/ipopt_qp.hpp"

namespace ppsbed::core::control {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Real-robot joint limits (deg; robotology/robots-configuration, see models/icub/README.md),
// by joint name without the arm prefix.
struct NamedLimit {
  const char* name;
  double lo_deg, hi_deg;
};
constexpr NamedLimit kRealRobotLimits[] = {
    {"torso_pitch", -20, 70},     {"torso_roll", -30, 30},   {"torso_yaw", -50, 50},
    {"shoulder_pitch", -95.5, 8}, {"shoulder_roll", 0, 160}, {"shoulder_yaw", -32, 80},
    {"elbow", 15, 106},           {"wrist_prosup", -60, 60}, {"wrist_pitch", -80, 25},
    {"wrist_yaw", -20, 25},
};
constexpr const char* kJointSuffixes[kChainJoints] = {
    "torso_pitch",  "torso_roll", "torso_yaw",    "shoulder_pitch", "shoulder_roll",
    "shoulder_yaw", "elbow",      "wrist_prosup", "wrist_pitch",    "wrist_yaw"};

std::string prefix(Arm arm) { return arm == Arm::kLeft ? "l_" : "r_"; }

void requirePositive(double v, const char* key, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw ControlError(std::string("control.") + key + ": expected a finite value > 0 " + unit +
                       ", got " + std::to_string(v));
}
void requireNonNegative(double v, const char* key, const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw ControlError(std::string("control.") + key + ": expected a finite value >= 0 " + unit +
                       ", got " + std::to_string(v));
}

}  // namespace

std::string_view controlEventName(ControlEvent e) {
  switch (e) {
    case ControlEvent::kNone:
      return "none";
    case ControlEvent::kNonFiniteInput:
      return "non_finite_input";
    case ControlEvent::kSolverFailure:
      return "solver_failure";
  }
  return "unknown";
}

CableConstraints shoulderCableConstraints() {
  // iKin's iCubShoulderConstr (models/icub/README.md), degrees on (pitch q0, roll q1, yaw q2):
  //   1.71 (q0 − q1) ≥ −347;  −366.57 ≤ 1.71 (q0 − q1 − q2) ≤ 112.42;  −66.6 ≤ q1 + q2 ≤ 213.3.
  // Each side is linear in degrees, so in rad the coefficients stay and the offsets scale.
  CableConstraints c;
  c.C << 1.71, -1.71, 0.0, 1.71, -1.71, -1.71, 0.0, 1.0, 1.0;
  c.lo << -347.0 * kDeg, -366.57 * kDeg, -66.6 * kDeg;
  c.hi << kInf, 112.42 * kDeg, 213.3 * kDeg;
  return c;
}

Eigen::Matrix3d defaultHandOrientation(Arm) {
  const Eigen::Vector3d o(0.0, -0.707 * M_PI, 0.707 * M_PI);
  return Eigen::AngleAxisd(o.norm(), o.normalized()).toRotationMatrix();
}

void validateParams(const ControllerParams& p) {
  requirePositive(p.T_S, "T_S", "s");
  requirePositive(p.max_joint_velocity, "max_joint_velocity", "rad/s");
  requirePositive(p.torso_max_joint_velocity, "torso_max_joint_velocity", "rad/s");
  requireNonNegative(p.joint_limit_margin, "joint_limit_margin", "rad");
  requirePositive(p.position_weight, "position_weight", "");
  requireNonNegative(p.orientation_weight, "orientation_weight", "m/rad");
  requirePositive(p.damping, "damping", "m^2/rad^2");
  requireNonNegative(p.avoidance_gain, "avoidance_gain", "");
  requireNonNegative(p.avoidance_damping, "avoidance_damping", "m/rad");
  requireNonNegative(p.activation_cap, "activation_cap", "");
  requirePositive(p.ramp_width, "ramp_width", "");
  requireNonNegative(p.hysteresis, "hysteresis", "");
  requirePositive(p.attack_time, "attack_time", "s");
  requirePositive(p.release_time, "release_time", "s");
  requireNonNegative(p.ramp_speed, "ramp_speed", "rad/s");
  if (!(p.activation_threshold >= 0.0 && p.activation_threshold <= 1.0))
    throw ControlError("control.activation_threshold: expected a value in [0, 1], got " +
                       std::to_string(p.activation_threshold));
  requirePositive(p.trajectory_time, "trajectory_time", "s");
  if (!p.orientation_axis_angle.allFinite())
    throw ControlError("control.orientation: expected a finite axis-angle vector (rad)");
  requirePositive(p.ipopt.tol, "ipopt.tol", "");
  requirePositive(p.ipopt.max_cpu_time, "ipopt.max_cpu_time", "s");
  validateReference(p.reference);
}

ArmSpec ArmSpec::icub(Arm arm) {
  ArmSpec s;
  const std::string pre = prefix(arm);
  s.tip = pre + "hand_ee";
  s.forearm_frame = pre + "forearm_skin";
  for (int k = 0; k < kChainJoints; ++k) {
    s.joints[k] = (k < 3 ? std::string() : pre) + kJointSuffixes[k];
    s.limits[k] = {std::nan(""), std::nan("")};
    for (const auto& l : kRealRobotLimits)
      if (kJointSuffixes[k] == std::string(l.name))
        s.limits[k] = {l.lo_deg * kDeg, l.hi_deg * kDeg};
  }
  return s;
}

ReachingController::ReachingController(const kinematics::RobotModel& robot, ControllerParams params)
    : ReachingController(robot, params, ArmSpec::icub(params.arm)) {}

ReachingController::ReachingController(const kinematics::RobotModel& robot, ControllerParams params,
                                       const ArmSpec& arm)
    : params_(std::move(params)) {
  validateParams(params_);
  makeArmChain(robot, arm);
  elbow_index_ = 6;
  forearm_part_ = params_.arm == Arm::kLeft ? SkinPart::kLeftForearm : SkinPart::kRightForearm;
  hand_part_ = params_.arm == Arm::kLeft ? SkinPart::kLeftHand : SkinPart::kRightHand;

  setJointLimits(arm);
  n_ = params_.use_torso ? kChainJoints : kChainJoints - 3;
  for (int j = 0; j < n_; ++j) idx_[j] = params_.use_torso ? j : j + 3;

  kstate_ = kinematics::ChainState(chain_);
  J_.resize(6, kChainJoints);
  J_C_.resize(6, kChainJoints);
  q_cmd_ = Eigen::VectorXd::Zero(kChainJoints).cwiseMax(q_lo_).cwiseMin(q_hi_);
  q_lin_ = q_cmd_;
  if (params_.use_default_orientation)
    R_RD_ = defaultHandOrientation(params_.arm);
  else if (params_.orientation_axis_angle.norm() > 0.0)
    R_RD_ = Eigen::AngleAxisd(params_.orientation_axis_angle.norm(),
                              params_.orientation_axis_angle.normalized())
                .toRotationMatrix();
  cables_ = shoulderCableConstraints();
  reference_ = ReferenceGenerator(params_.reference);
  target_filter_ = MinJerkFilter(3, params_.T_S, params_.trajectory_time);
  velocity_filter_ = MinJerkFilter(n_, params_.T_S, params_.trajectory_time);
  if (params_.solver == SolverKind::kIpopt)
    solver_ = std::make_unique<IpoptQpSolver>(params_.ipopt);
  else
    solver_ = std::make_unique<ActiveSetQpSolver>();
  qp_.resize(n_, params_.shoulder_cable_constraints ? 3 : 0);
  sol_.x.setZero(n_);
  x0_.setZero(n_);

  initOutput();
}

void ReachingController::makeArmChain(const kinematics::RobotModel& robot, const ArmSpec& arm) {
  const std::string side = params_.arm == Arm::kLeft ? "left" : "right";
  const std::string& tip = arm.tip;
  for (const std::string& frame : {arm.base, tip, arm.forearm_frame})
    if (!robot.hasLink(frame))
      throw ControlError("robot model '" + robot.source + "': no frame '" + frame +
                         "' (needed by the " + side + "-arm reaching controller)");
  const std::string& root = robot.links[0].name;
  try {
    if (kinematics::makeChain(robot, root, arm.base).size() != 0)
      throw ControlError("robot model '" + robot.source + "': the " + side + " arm's base '" +
                         arm.base + "' is moved by joints (expected it fixed to the root '" + root +
                         "')");
    kinematics::makeChain(robot, arm.base, tip);
    chain_ = kinematics::makeChain(robot, root, tip);
  } catch (const kinematics::ModelError& e) {
    throw ControlError(std::string("robot model '") + robot.source + "': no chain " + arm.base +
                       " -> " + tip + ": " + e.what());
  }
  if (chain_.size() != kChainJoints)
    throw ControlError("robot model '" + robot.source + "': chain " + arm.base + " -> " + tip +
                       " has " + std::to_string(chain_.size()) + " joints, expected 10");
  for (int k = 0; k < kChainJoints; ++k) {
    if (chain_.joint_names[k] != arm.joints[k])
      throw ControlError("robot model '" + robot.source + "': joint " + std::to_string(k) +
                         " of chain " + arm.base + " -> " + tip + " is '" + chain_.joint_names[k] +
                         "', expected '" + arm.joints[k] + "'");
  }
}

void ReachingController::setJointLimits(const ArmSpec& arm) {
  q_lo_ = chain_.lower;
  q_hi_ = chain_.upper;
  if (params_.real_robot_limits)
    for (int k = 0; k < kChainJoints; ++k)
      if (!std::isnan(arm.limits[k].first)) {
        q_lo_[k] = std::max(q_lo_[k], arm.limits[k].first);
        q_hi_[k] = std::min(q_hi_[k], arm.limits[k].second);
      }
  q_lo_.array() += params_.joint_limit_margin;
  q_hi_.array() -= params_.joint_limit_margin;
  for (int k = 0; k < kChainJoints; ++k)
    if (!(q_lo_[k] < q_hi_[k]))
      throw ControlError("control.joint_limit_margin: joint '" + chain_.joint_names[k] +
                         "' has no range left between its limits");
  if (!arm.shoulder_cables) params_.shoulder_cable_constraints = false;
}

void ReachingController::initOutput() {
  out_.num_vars = n_;
  out_.chain_index = idx_;
  out_.q_lin = q_lin_;
  out_.q_cmd = q_cmd_;
  for (VecN* v : {&out_.qdot_star, &out_.qdot_cmd, &out_.vel_nominal_lo, &out_.vel_nominal_hi,
                  &out_.vel_adapted_lo, &out_.vel_adapted_hi, &out_.box_lo, &out_.box_hi,
                  &out_.s[0], &out_.s[1]})
    v->setZero(n_);
  for (int j = 0; j < n_; ++j) {
    const int k = idx_[j];
    const double v = k < 3 ? params_.torso_max_joint_velocity : params_.max_joint_velocity;
    const bool locked = (k == 1 && params_.lock_torso_roll);
    out_.vel_nominal_lo[j] = locked ? 0.0 : -v;
    out_.vel_nominal_hi[j] = locked ? 0.0 : v;
  }
  Eigen::AngleAxisd o_d(R_RD_);
  out_.o_d = o_d.angle() * o_d.axis();
}

ReachingController::~ReachingController() = default;

Eigen::Isometry3d ReachingController::handPose(const Eigen::VectorXd& q) {
  kinematics::forwardKinematics(chain_, kstate_, q);
  return kstate_.X_BT;
}

void ReachingController::reset(double t, const Eigen::VectorXd& q) {
  if (q.size() != kChainJoints || !q.allFinite() || !std::isfinite(t))
    throw ControlError("control reset: expected a finite configuration of " +
                       std::to_string(kChainJoints) + " joints (chain order) and a finite time");
  q_cmd_ = q.cwiseMax(q_lo_).cwiseMin(q_hi_);
  q_lin_ = q_cmd_;
  const Eigen::Vector3d p_RE = handPose(q_cmd_).translation();
  VecN p(3);
  p = p_RE;
  reference_.start(t, p_RE);
  // The filter holds x_d − feedforward: start it there so that x_t starts at the hand.
  p = p_RE - reference_.feedforward(t);
  target_filter_.reset(p);
  velocity_filter_.reset(VecN::Zero(n_));
  x0_.setZero(n_);
  ramp_.fill(0.0);
  on_.fill(false);
  out_.t = t;
  out_.q_lin = q_lin_;
  out_.q_cmd = q_cmd_;
  out_.x_n = p_RE;
  out_.x_t = p_RE;
  started_ = true;
}

void ReachingController::setTarget(double t, const Eigen::Vector3d& p_RD) {
  if (!p_RD.allFinite())
    throw ControlError("control target: expected a finite position (m), got (" +
                       std::to_string(p_RD.x()) + ", " + std::to_string(p_RD.y()) + ", " +
                       std::to_string(p_RD.z()) + ")");
  ReferenceParams r = params_.reference;
  r.kind = ReferenceKind::kStatic;
  r.p_RD = p_RD;
  setReference(t, r);
}

void ReachingController::setReference(double t, const ReferenceParams& reference) {
  validateReference(reference);
  const Eigen::Vector3d ff_before = reference_.feedforward(t);
  params_.reference = reference;
  reference_ = ReferenceGenerator(reference);
  reference_.start(t, handPose(q_cmd_).translation());
  // Keep x_t continuous across the change of the fed-forward part.
  VecN d(3);
  d = ff_before - reference_.feedforward(t);
  target_filter_.shift(d);
}

void ReachingController::fail(ControlEvent e, QpStatus status) {
  out_.event = e;
  out_.status = status;
  out_.safe_fallback = true;
  out_.qdot_star.setZero(n_);
  out_.qdot_cmd.setZero(n_);
  velocity_filter_.reset(VecN::Zero(n_));
  x0_.setZero(n_);
  out_.q_cmd = q_cmd_;  // hold the last (valid) joint targets
  ++failures_;
}

void ReachingController::finish(const VecN& qdot) {
  out_.qdot_star = qdot;
  if (params_.filter == FilterMode::kVelocity) {
    // The filtered velocity f may leave the feasible set; q̇* is inside it, and so is every
    // point of the segment q̇* + α (f − q̇*) up to the largest α ≤ 1 that keeps the rows.
    const VecN& f = velocity_filter_.step(qdot);
    VecN d = f.cwiseMax(out_.box_lo).cwiseMin(out_.box_hi) - qdot;
    double alpha = 1.0;
    for (int r = 0; r < qp_.numRows(); ++r) {
      const double ad = qp_.A.row(r).dot(d), ax = qp_.A.row(r).dot(qdot);
      if (ad > 0.0) alpha = std::min(alpha, std::max(0.0, (qp_.ub_a[r] - ax) / ad));
      if (ad < 0.0) alpha = std::min(alpha, std::max(0.0, (qp_.lb_a[r] - ax) / ad));
    }
    out_.qdot_cmd = qdot + alpha * d;
  } else {
    out_.qdot_cmd = qdot;
  }
  for (int j = 0; j < n_; ++j) {
    const int k = idx_[j];
    q_cmd_[k] = std::clamp(q_lin_[k] + params_.T_S * out_.qdot_cmd[j], q_lo_[k], q_hi_[k]);
  }
  out_.q_cmd = q_cmd_;
  x0_ = qdot;
}

bool ReachingController::inputsFinite(double t, const Eigen::VectorXd& q_measured,
                                      std::span<const PpsPartReading> pps) const {
  bool finite = std::isfinite(t) && q_measured.size() == kChainJoints && q_measured.allFinite();
  const double thr = params_.activation_threshold;
  for (const PpsPartReading& r : pps) {
    if (r.part != forearm_part_ && r.part != hand_part_) continue;
    if (!std::isfinite(r.a_pps)) finite = false;
    if (r.a_pps > thr && (!r.p_RC.allFinite() || !r.n_RC.allFinite())) finite = false;
  }
  return finite;
}

void ReachingController::linearize(const Eigen::VectorXd& q_measured) {
  if (params_.linearize_at_measured) {
    for (int j = 0; j < n_; ++j) q_lin_[idx_[j]] = q_measured[idx_[j]];
  } else {
    q_lin_ = q_cmd_;
  }
  out_.q_lin = q_lin_;
  kinematics::forwardKinematics(chain_, kstate_, q_lin_);
  kinematics::tipJacobian(chain_, kstate_, J_);
}

void ReachingController::trackingTarget(double t) {
  // x_t = filter(x_d − f(t)) + f(t + T_S): the filter smooths the reference's jumps, the
  // fed-forward motion f (the circle) is handed to the QP one step ahead, unfiltered.
  const Eigen::Vector3d x_d = reference_.target(t);
  Eigen::Vector3d x_t = x_d - reference_.feedforward(t);
  if (params_.filter == FilterMode::kTarget) {
    VecN u(3);
    u = x_t;
    x_t = target_filter_.step(u);
  }
  x_t += reference_.feedforward(t + params_.T_S);
  const Eigen::Vector3d x_n = kstate_.X_BT.translation();
  const Eigen::Matrix3d R_n = kstate_.X_BT.linear();
  out_.x_d = x_d;
  out_.x_t = x_t;
  out_.x_n = x_n;
  const Eigen::AngleAxisd aa_n(R_n);
  out_.o_n = aa_n.angle() * aa_n.axis();
  const Eigen::AngleAxisd aa_err(R_RD_ * R_n.transpose());
  e_.head<3>() = x_t - x_n;
  e_.tail<3>() = aa_err.angle() * aa_err.axis();
  out_.position_error = e_.head<3>().norm();
  out_.orientation_error = std::abs(aa_err.angle());
}

void ReachingController::buildCost() {
  // Cost / T_S²: ‖W(e/T_S − J q̇)‖² + λ‖q̇‖² = ½ q̇ᵀHq̇ + gᵀq̇ + c (m²/s²). Dividing by T_S²
  // changes nothing in the optimum and gives the solvers an H of order one.
  const double T = params_.T_S;
  const double w_o = params_.track_orientation ? params_.orientation_weight : 0.0;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxVars> Jw(6, n_);
  for (int j = 0; j < n_; ++j) Jw.col(j) = J_.col(idx_[j]);
  Jw.topRows<3>() *= params_.position_weight;
  Jw.bottomRows<3>() *= w_o;
  Eigen::Matrix<double, 6, 1> e = e_;
  e.head<3>() *= params_.position_weight;
  e.tail<3>() *= w_o;
  e /= T;
  qp_.H.noalias() = 2.0 * (Jw.transpose() * Jw);
  qp_.H.diagonal().array() += 2.0 * params_.damping;
  qp_.g.noalias() = -2.0 * (Jw.transpose() * e);
  qp_.c = e.squaredNorm();
}

double ReachingController::switchFactor(int slot, double a) {
  // Whether a part's control point acts, and how far its bounds are reshaped (r ∈ [0, 1]).
  const double thr = params_.activation_threshold;
  switch (params_.switch_mode) {
    case SwitchMode::kHard:
      return a > thr ? 1.0 : 0.0;
    case SwitchMode::kHysteresis:
      on_[slot] = on_[slot] ? a > thr - params_.hysteresis : a > thr;
      return on_[slot] ? 1.0 : 0.0;
    case SwitchMode::kRamp: {
      // The ramp in activation, then limited in rate: r rises to 1 in attack_time at the
      // fastest and falls to 0 in release_time. A receptive field's edge is a step in
      // activation (a part leaving a field's cone drops from above the threshold to 0); the
      // rate limit keeps the bounds continuous in time there too.
      const double target = a > thr ? std::min(1.0, (a - thr) / params_.ramp_width) : 0.0;
      const double up = params_.T_S / params_.attack_time,
                   down = params_.T_S / params_.release_time;
      ramp_[slot] = std::clamp(target, ramp_[slot] - down, ramp_[slot] + up);
      if (ramp_[slot] < 1e-9) ramp_[slot] = 0.0;  // released: not 1e-16 of a control point
      return ramp_[slot];
    }
  }
  return 0.0;
}

void ReachingController::avoidanceBounds(std::span<const PpsPartReading> pps) {
  out_.vel_adapted_lo = out_.vel_nominal_lo;
  out_.vel_adapted_hi = out_.vel_nominal_hi;
  const AvoidanceTerms terms{params_.avoidance_law, params_.avoidance_gain,
                             params_.avoidance_damping,
                             params_.switch_mode == SwitchMode::kRamp ? params_.ramp_speed : 0.0};
  // One control point per part of this arm (forearm, hand), from its reading; a part whose
  // ramp is still releasing acts with its last reading above the threshold.
  std::array<const PpsPartReading*, 2> now{};
  for (const PpsPartReading& r : pps)
    if (r.part == forearm_part_ || r.part == hand_part_) now[r.part == forearm_part_ ? 0 : 1] = &r;
  const double thr = params_.activation_threshold;
  for (int slot_part = 0; slot_part < 2; ++slot_part) {
    const double a_now = now[slot_part] ? now[slot_part]->a_pps : 0.0;
    const double ramp = switchFactor(slot_part, a_now);
    if (now[slot_part] && a_now > thr) held_[slot_part] = *now[slot_part];
    SignHold& hold = sign_hold_[slot_part];
    if (!(ramp > 0.0)) {
      hold.reset();
      continue;
    }
    hold.up = params_.T_S / params_.attack_time;
    hold.down = params_.T_S / params_.release_time;
    const PpsPartReading& r = a_now > thr ? *now[slot_part] : held_[slot_part];
    const int last = slot_part == 0 ? elbow_index_ : kChainJoints - 1;
    kinematics::pointJacobian(chain_, kstate_, r.p_RC, last, J_C_);
    Matrix3Xn Jc(3, n_);
    std::array<bool, kMaxVars> affected{};
    for (int j = 0; j < n_; ++j) {
      Jc.col(j) = J_C_.col(idx_[j]).head<3>();
      affected[j] = idx_[j] <= last && out_.vel_nominal_hi[j] > out_.vel_nominal_lo[j];
    }
    const double a =
        params_.activation_cap > 0.0 ? std::min(r.a_pps, params_.activation_cap) : r.a_pps;
    const int slot = out_.num_control_points;
    // Each point's own bounds, then their intersection (max of the lower, min of the upper
    // bounds: the same as reshaping one after the other).
    out_.point_lo[slot] = out_.vel_nominal_lo;
    out_.point_hi[slot] = out_.vel_nominal_hi;
    reshapeVelocityBounds(
        Jc, r.n_RC, a, ramp, terms, affected, out_.vel_nominal_lo, out_.vel_nominal_hi,
        out_.point_lo[slot], out_.point_hi[slot], out_.s[slot],
        params_.switch_mode == SwitchMode::kRamp && params_.sign_hold ? &hold : nullptr);
    out_.vel_adapted_lo = out_.vel_adapted_lo.cwiseMax(out_.point_lo[slot]);
    out_.vel_adapted_hi = out_.vel_adapted_hi.cwiseMin(out_.point_hi[slot]);
    out_.control_point_part[slot] = slot_part == 0 ? forearm_part_ : hand_part_;
    out_.ramp[slot] = ramp;
    ++out_.num_control_points;
  }
}

void ReachingController::boxBounds() {
  const double T = params_.T_S;
  for (int j = 0; j < n_; ++j) {
    const int k = idx_[j];
    const double lo_p = (q_lo_[k] - q_lin_[k]) / T, hi_p = (q_hi_[k] - q_lin_[k]) / T;
    double a = std::max(out_.vel_nominal_lo[j], lo_p), b = std::min(out_.vel_nominal_hi[j], hi_p);
    if (a > b) {  // q̄ outside its limits (measured q): head back as fast as allowed
      a = b = (lo_p > out_.vel_nominal_hi[j]) ? out_.vel_nominal_hi[j] : out_.vel_nominal_lo[j];
    }
    double alo = out_.vel_adapted_lo[j], ahi = out_.vel_adapted_hi[j];
    if (alo > ahi) {
      // Two control points push this joint in opposite directions (the same threat seen by
      // the hand and the forearm): let the joint move anywhere between the two demands, and
      // the task decide, rather than make the problem infeasible and freeze the arm.
      std::swap(alo, ahi);
      out_.avoidance_conflict = true;
    }
    if (alo > b || ahi < a) out_.avoidance_limited = true;
    qp_.lb[j] = std::clamp(alo, a, b);
    qp_.ub[j] = std::clamp(ahi, a, b);
  }
  out_.box_lo = qp_.lb;
  out_.box_hi = qp_.ub;
}

void ReachingController::cableRows() {
  // Shoulder cable constraints, one step ahead: lo ≤ C (q̄ + T q̇) ≤ hi.
  if (qp_.numRows() == 0) return;
  const double T = params_.T_S;
  qp_.A.setZero();
  const int s0 = params_.use_torso ? 3 : 0;
  const Eigen::Vector3d q_sh = q_lin_.segment<3>(3);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) qp_.A(r, s0 + c) = cables_.C(r, c);
    const double cq = cables_.C.row(r).dot(q_sh);
    // A start outside a cable constraint may not get worse (q̇ = 0 stays feasible).
    qp_.lb_a[r] = std::min((cables_.lo[r] - cq) / T, 0.0);
    qp_.ub_a[r] = std::max((cables_.hi[r] - cq) / T, 0.0);
  }
}

QpStatus ReachingController::solve() {
  const auto t0 = std::chrono::steady_clock::now();
  QpStatus st = solver_->solve(qp_, x0_, sol_);
  if (st == QpStatus::kInfeasible && out_.num_control_points > 0) {
    // Avoidance bounds that force a joint to move (a bound excluding q̇ = 0) can conflict
    // with the shoulder cable rows. Keep every restriction but the forcing: with q̇ = 0 in
    // every interval the problem is feasible again, and the arm still may not move towards
    // the threat.
    for (int j = 0; j < n_; ++j) {
      qp_.lb[j] = std::min(qp_.lb[j], 0.0);
      qp_.ub[j] = std::max(qp_.ub[j], 0.0);
    }
    out_.box_lo = qp_.lb;
    out_.box_hi = qp_.ub;
    out_.avoidance_relaxed = true;
    st = solver_->solve(qp_, x0_, sol_);
  }
  out_.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out_.iterations = sol_.iterations;
  out_.status = st;
  out_.active_box = sol_.active_box;
  out_.active_rows = sol_.active_rows;
  return st;
}

const ControlStep& ReachingController::step(double t, const Eigen::VectorXd& q_measured,
                                            std::span<const PpsPartReading> pps) {
  out_.t = t;
  out_.event = ControlEvent::kNone;
  out_.safe_fallback = false;
  out_.num_control_points = 0;
  out_.avoidance_limited = false;
  out_.avoidance_conflict = false;
  out_.avoidance_relaxed = false;
  out_.iterations = 0;
  out_.solve_time_s = 0.0;
  for (int c = 0; c < kMaxControlPoints; ++c) {
    out_.s[c].setZero(n_);
    out_.ramp[c] = 0.0;
  }
  if (!inputsFinite(t, q_measured, pps)) {
    fail(ControlEvent::kNonFiniteInput, QpStatus::kNumerical);
    return out_;
  }
  if (!started_) reset(t, q_measured);
  linearize(q_measured);
  trackingTarget(t);
  buildCost();
  avoidanceBounds(pps);
  boxBounds();
  cableRows();
  const QpStatus st = solve();
  if (st != QpStatus::kOptimal || sol_.x.size() != n_ || !sol_.x.allFinite()) {
    fail(ControlEvent::kSolverFailure, st == QpStatus::kOptimal ? QpStatus::kNumerical : st);
    return out_;
  }
  out_.cost = sol_.cost;
  // Interior-point solutions sit inside the box up to its tolerance: clip exactly.
  VecN qdot = sol_.x.cwiseMax(qp_.lb).cwiseMin(qp_.ub);
  finish(qdot);
  return out_;
}

}  // namespace ppsbed::core::control
