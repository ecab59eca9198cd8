#pragma once
// The reaching controller with whole-arm avoidance (Nguyen et al., HRI 2018, "Reaching with
// avoidance on the whole arm surface"; facts of the authors' released react-control code).
//
// Every T_S it solves, over the controlled joint velocities q̇ (n = 7 arm joints, or 10
// with the torso; torso roll lockable),
//
//   q̇* = argmin ‖W (x_t − (x̄ + T_S J(q̄) q̇))‖² + λ T_S² ‖q̇‖²
//        s.t.  q_L ≤ q̄ + T_S q̇ ≤ q_U                 (one step ahead)
//              q̇_L ≤ q̇ ≤ q̇_U                        (±25 deg/s, reshaped by avoidance)
//              c_lo ≤ C (q̄ + T_S q̇) ≤ c_hi            (shoulder cable lengths, on by default)
//
// where x is the 6D hand pose in the root frame R (position in m; orientation as the
// axis·angle error log(R_d R_nᵀ), rad, whose linearisation is T_S·ω), J the 6 × n
// geometric Jacobian (rows 0–2 linear, 3–5 angular, root frame), x_t the target after the
// minimum-jerk filter, q̄ the configuration it is linearised at (the commanded one by
// default). The chain is root_link → {l,r}_hand_ee: torso pitch, roll, yaw, then the 7 arm
// joints (chain order; q vectors of this class have these 10 entries).
//
// Avoidance: every PPS reading of this arm's forearm or hand with a_PPS above the threshold
// reshapes the velocity bounds (avoidance.hpp): forearm points act on the joints up to the
// elbow (the torso's too when it is controlled), hand points on all of them. How the bounds
// switch on (ControllerParams::switch_mode): the paper's hard switch at the threshold; a
// ramp (default) r = min(1, (a − threshold) / ramp_width) that moves them continuously from
// the nominal bounds to the law's, so that a part resting near the threshold distance does
// not make the arm cycle — r limited in rate (0 → 1 in attack_time at the fastest, 1 → 0 in
// release_time, a releasing part acting with its last reading above the threshold), since a
// receptive field's edge is a step in activation; or hysteresis (on above the threshold, off
// below it − hysteresis).
//
// The solution (or, in FilterMode::kVelocity, its minimum-jerk filtered version, pulled
// back towards q̇* as far as needed to keep the box and the cable rows) is integrated to joint
// position targets q_cmd (for position-direct motors), clamped to the joint limits. Any non-finite
// input or solver failure yields the safe command q̇ = 0, a status and an event in the ControlStep;
// the controller never emits NaN and never commands a position outside the joint limits.
//
// The QP handed to the solver is this cost divided by T_S² (same optimum, H of order one).
// step() allocates nothing (all state is preallocated), with the default active-set solver.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <span>
#include <string_view>

#include "core/control/avoidance.hpp"
#include "core/control/errors.hpp"
#include "core/control/min_jerk.hpp"
#include "core/control/params.hpp"
#include "core/control/qp.hpp"
#include "core/control/reference.hpp"
#include "core/kinematics/chain.hpp"
#include "core/msg/messages.hpp"

namespace ppsbed::core::control {

inline constexpr int kChainJoints = 10;  // torso (3) + arm (7)
inline constexpr int kMaxControlPoints = 2;

enum class ControlEvent : int { kNone = 0, kNonFiniteInput, kSolverFailure };
std::string_view controlEventName(ControlEvent e);

// Everything one control period computed (logged every T_S by the scenario runner).
// Per-joint vectors over the controlled joints have num_vars entries, variable j being
// chain joint chain_index[j]; chain-order vectors have kChainJoints entries.
struct ControlStep {
  double t = 0.0;
  int num_vars = 0;
  std::array<int, kMaxVars> chain_index{};
  VecN q_lin;      // chain order: configuration the QP was linearised at (rad)
  VecN q_cmd;      // chain order: joint position targets after this step (rad)
  VecN qdot_star;  // solver output (rad/s); 0 on failure
  VecN qdot_cmd;   // commanded velocity after the filter (rad/s), integrated into q_cmd
  VecN vel_nominal_lo, vel_nominal_hi;  // nominal velocity bounds (rad/s)
  VecN vel_adapted_lo, vel_adapted_hi;  // after avoidance (rad/s)
  VecN box_lo, box_hi;                  // ∩ one-step joint limits: the QP's box (rad/s)
  VecN s[kMaxControlPoints];            // avoidance vector per control point (rad/s)
  double ramp[kMaxControlPoints] = {};  // how far its bounds were reshaped (0..1, switch mode)
  // The bounds as each control point alone reshapes the nominal ones (vel_adapted_lo/hi is
  // their intersection): which approach moved which bound (scenarios/episodes.hpp).
  VecN point_lo[kMaxControlPoints], point_hi[kMaxControlPoints];
  int num_control_points = 0;  // readings acting this step
  core::SkinPart control_point_part[kMaxControlPoints]{};
  bool avoidance_limited = false;   // an avoidance bound was cut by a joint limit
  bool avoidance_conflict = false;  // two control points pushed a joint in opposite directions
  bool avoidance_relaxed = false;   // forcing bounds were relaxed to keep the QP feasible
  Eigen::Vector3d x_d = Eigen::Vector3d::Zero();  // reference (root, m)
  Eigen::Vector3d x_t = Eigen::Vector3d::Zero();  // after the min-jerk filter
  Eigen::Vector3d x_n = Eigen::Vector3d::Zero();  // current hand position (at q_lin)
  Eigen::Vector3d o_d = Eigen::Vector3d::Zero();  // target orientation, axis·angle (rad)
  Eigen::Vector3d o_n = Eigen::Vector3d::Zero();  // current orientation, axis·angle
  double position_error = 0.0;                    // ‖x_t − x_n‖ (m)
  double orientation_error = 0.0;                 // angle of R_d R_nᵀ (rad)
  QpStatus status = QpStatus::kOptimal;
  ControlEvent event = ControlEvent::kNone;
  bool safe_fallback = false;  // q̇ = 0 was commanded because of the event
  int iterations = 0;
  double solve_time_s = 0.0;  // wall time of the solver call (diagnostic only)
  double cost = 0.0;          // QP objective at q̇*: the cost above divided by T_S² (m²/s²)
  std::array<Side, kMaxVars> active_box{};
  std::array<Side, kMaxRows> active_rows{};
};

// The iCub shoulder cable-length constraints (iKin's iCubShoulderConstr; models/icub/README.md)
// on (shoulder pitch, roll, yaw)
// in rad: lo ≤ C q ≤ hi, 3 rows (the degree offsets converted to rad).
struct CableConstraints {
  Eigen::Matrix3d C;
  Eigen::Vector3d lo, hi;
};
CableConstraints shoulderCableConstraints();

// The default "palms inwards" hand orientation R_RE for an arm (axis·angle
// (0, −0.707π, +0.707π), the released code's value).
Eigen::Matrix3d defaultHandOrientation(Arm arm);

// Checks every parameter; throws ControlError naming the parameter (negative gains,
// non-finite targets, T_S ≤ 0, ...).
void validateParams(const ControllerParams& p);

// Which robot the controller drives: the chain from `base` to the end-effector frame `tip`
// (the chain is cut from the model's root frame R; `base` must hang on it by fixed joints
// only), its 10 revolute joints by URDF name in chain order (the roles torso pitch, roll,
// yaw, shoulder pitch, roll, yaw, elbow, wrist prosup, pitch, yaw), the forearm skin frame
// (checked to exist), the real-robot joint limits per chain joint (rad; NaN: none, the URDF's
// only) and whether the iCub's shoulder cable rows apply. A robot profile gives them
// (core/robot); icub() is the repository's iCub.
struct ArmSpec {
  std::string base = "root_link";
  std::string tip;
  std::array<std::string, kChainJoints> joints;
  std::string forearm_frame;
  std::array<std::pair<double, double>, kChainJoints> limits;
  bool shoulder_cables = true;
  static ArmSpec icub(Arm arm);
};

class ReachingController {
 public:
  // Builds the chain root_link → {l,r}_hand_ee and checks its joints and the forearm skin
  // frame; throws ControlError naming the missing frame/joint, or a bad parameter.
  ReachingController(const kinematics::RobotModel& robot, ControllerParams params);
  // The same for the arm a spec describes (a robot profile's).
  ReachingController(const kinematics::RobotModel& robot, ControllerParams params,
                     const ArmSpec& arm);
  ~ReachingController();
  ReachingController(const ReachingController&) = delete;
  ReachingController& operator=(const ReachingController&) = delete;

  // Starts at configuration q (chain order, 10 entries; clamped into the joint limits) at
  // time t: integrator, filters and reference start here. Throws ControlError if q is
  // non-finite or of the wrong size.
  void reset(double t, const Eigen::VectorXd& q);
  // A new static target / reference, started at time t from the current hand position.
  // Throws ControlError on NaN or bad parameters.
  void setTarget(double t, const Eigen::Vector3d& p_RD);
  void setReference(double t, const ReferenceParams& reference);

  // One control period at time t. q_measured: chain order (10 entries). pps: readings of
  // any parts (those of the other arm are ignored). Never throws; allocation-free.
  const ControlStep& step(double t, const Eigen::VectorXd& q_measured,
                          std::span<const core::PpsPartReading> pps);
  const ControlStep& step(double t, const Eigen::VectorXd& q_measured,
                          const core::PpsReading& pps) {
    return step(t, q_measured, std::span<const core::PpsPartReading>(pps.parts));
  }

  const ControllerParams& params() const { return params_; }
  const kinematics::ChainModel& chain() const { return chain_; }
  const Eigen::VectorXd& lowerLimits() const { return q_lo_; }  // chain order, rad
  const Eigen::VectorXd& upperLimits() const { return q_hi_; }
  const Eigen::VectorXd& commandedPositions() const { return q_cmd_; }
  const ControlStep& lastStep() const { return out_; }
  // The QP of the last step (for solver comparisons and benchmarks).
  const QpProblem& lastProblem() const { return qp_; }
  int failureCount() const { return failures_; }
  int elbowIndex() const { return elbow_index_; }  // chain index of the elbow joint
  // Hand pose for a chain configuration (root frame).
  Eigen::Isometry3d handPose(const Eigen::VectorXd& q);

 private:
  // The constructor's parts, in order.
  void makeArmChain(const kinematics::RobotModel& robot, const ArmSpec& arm);
  void setJointLimits(const ArmSpec& arm);
  void initOutput();

  // The stages of step(), in order.
  bool inputsFinite(double t, const Eigen::VectorXd& q_measured,
                    std::span<const PpsPartReading> pps) const;
  void linearize(const Eigen::VectorXd& q_measured);
  void trackingTarget(double t);
  void buildCost();
  double switchFactor(int slot, double a);
  void avoidanceBounds(std::span<const PpsPartReading> pps);
  void boxBounds();
  void cableRows();
  QpStatus solve();
  void fail(ControlEvent e, QpStatus status);
  void finish(const VecN& qdot);

  ControllerParams params_;
  kinematics::ChainModel chain_;
  kinematics::ChainState kstate_;
  kinematics::Matrix6Xd J_, J_C_;
  Eigen::VectorXd q_lo_, q_hi_, q_cmd_, q_lin_;
  int n_ = 7;
  int elbow_index_ = 6;
  std::array<int, kMaxVars> idx_{};
  core::SkinPart forearm_part_{}, hand_part_{};
  Eigen::Matrix3d R_RD_ = Eigen::Matrix3d::Identity();
  CableConstraints cables_;
  ReferenceGenerator reference_;
  MinJerkFilter target_filter_, velocity_filter_;
  std::unique_ptr<QpSolver> solver_;
  QpProblem qp_;
  QpSolution sol_;
  ControlStep out_;
  VecN x0_;
  Eigen::Matrix<double, 6, 1> e_ = Eigen::Matrix<double, 6, 1>::Zero();  // task error
  std::array<bool, 2> on_{};              // hysteresis: forearm / hand control point switched on
  std::array<double, 2> ramp_{};          // ramp: forearm / hand ramp factor, rate-limited
  std::array<PpsPartReading, 2> held_{};  // their last readings above the threshold
  std::array<SignHold, 2> sign_hold_{};   // ramp: the joints' directions per control point
  int failures_ = 0;
  bool started_ = false;
};

}  // namespace ppsbed::core::control
