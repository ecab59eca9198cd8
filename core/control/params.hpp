#pragma once
// Parameters of the reaching controller with whole-arm avoidance (Nguyen et al., HRI 2018;
// core/control/README.md).
// Units: SI, angles in rad, velocities in rad/s; the `_deg` suffix marks the exceptions.
// Every default is the paper's choice unless its comment says otherwise.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/control/ipopt_qp.hpp"

namespace ppsbed::core::control {

enum class Arm { kLeft, kRight };
enum class SolverKind { kActiveSet, kIpopt };
// What the minimum-jerk filter smooths: the Cartesian target x_d → x_t (the released
// code's reference generator, default), the commanded joint velocities, or nothing.
enum class FilterMode { kTarget, kVelocity, kNone };
enum class ReferenceKind { kStatic, kCircle, kWaypoints };
// The avoidance law (avoidance.hpp): the paper's s = −J_Cᵀ n_C V_C a, or the same direction
// scaled so that V_C is the speed at which C is pushed away (the default, consistent units).
enum class AvoidanceLaw { kNormalized, kPaper };
// How a control point's bounds switch on as a_PPS passes the threshold: the paper's hard
// switch, a ramp over `ramp_width` of activation (continuous bounds, the default), or
// hysteresis (on above the threshold, off below threshold − `hysteresis`).
enum class SwitchMode { kRamp, kHard, kHysteresis };

struct Waypoint {
  double t = 0.0;                                  // s after the reference starts
  Eigen::Vector3d p_RD = Eigen::Vector3d::Zero();  // position target, root frame (m)
};

struct ReferenceParams {
  ReferenceKind kind = ReferenceKind::kStatic;
  // Static target (and the point the circle is started from, see below), root frame, m.
  Eigen::Vector3d p_RD = Eigen::Vector3d(-0.3, -0.15, 0.1);
  // Circle: centre = the end-effector position when the reference starts; in the y–z plane
  // y = c_y + r cos(2πf t), z = c_z + r sin(2πf t) (the released code's "circle" command).
  double circle_radius = 0.08;     // m
  double circle_frequency = 0.27;  // Hz
  // Waypoints: waypoint i is the target from its t until the next one's t (sorted by t).
  std::vector<Waypoint> waypoints;
  // The circle's motion fed forward to the QP, one step ahead, around the filtered centre
  // (true, the default): the hand tracks x_d itself. false: the filter smooths the whole
  // x_d, and the hand trails a lagging, shrunken copy of the circle (the released code).
  bool feedforward = true;
};

struct ControllerParams {
  Arm arm = Arm::kLeft;
  double T_S = 0.020;  // control period (s)

  // Joints: the 7 arm joints, or 10 with the torso (pitch, roll, yaw); torso roll lockable.
  bool use_torso = false;
  bool lock_torso_roll = true;
  double max_joint_velocity = 25.0 * 3.14159265358979323846 / 180.0;  // ±25 deg/s (paper)
  double torso_max_joint_velocity = 25.0 * 3.14159265358979323846 / 180.0;
  // Joint position limits: the URDF's (DH tables) intersected with the tighter limits of
  // the real robot (default; models/icub/README.md gives them and their source), shrunk on
  // both sides by `joint_limit_margin` (rad).
  bool real_robot_limits = true;
  double joint_limit_margin = 0.0;
  bool shoulder_cable_constraints = true;

  // Cost ‖W (x_t − x − T_S J q̇)‖² + λ T_S² ‖q̇‖², W = diag(w_p I₃, w_o I₃).
  // w_p = 1 (position in m), w_o in m/rad: a 1 rad orientation error weighs as w_o metres.
  // λ (m²/rad², "damping") makes H positive definite (n ≥ 7 > 6 task rows); it is small
  // against the arm's squared task-space singular values (≈ 10⁻²), so it only removes the
  // null-space ambiguity and damps near singularities.
  double position_weight = 1.0;
  double orientation_weight = 0.1;  // m/rad: position first, as in the released code
  double damping = 1e-4;            // λ, m²/rad²
  // Orientation target of the hand frame as axis·angle in the root frame (rad). Empty
  // (`use_default_orientation`): "palms pointing inwards", the released code's
  // o = (0, −0.707π, +0.707π) for the left hand (the same rotation serves the right hand).
  bool use_default_orientation = true;
  Eigen::Vector3d orientation_axis_angle = Eigen::Vector3d::Zero();
  bool track_orientation = true;  // false: 3D position task only

  // Avoidance (avoidance.hpp): kNormalized s = −v V_C a / (‖v‖² + ρ²), v = J_Cᵀ n_C, V_C in
  // m/s per unit activation; kPaper s = −v V_C a, V_C in rad/s per (m/rad).
  AvoidanceLaw avoidance_law = AvoidanceLaw::kNormalized;
  double avoidance_gain = 1.0;        // V_C (see the law)
  double avoidance_damping = 0.02;    // ρ, m/rad (kNormalized)
  double activation_threshold = 0.2;  // a_PPS above which a control point acts
  // a_PPS is used as it comes (the paper: a boosted part, θ > 0, reaches up to 1 + θ and is
  // avoided harder); > 0 caps it there (1 was this code's earlier choice).
  double activation_cap = 0.0;
  SwitchMode switch_mode = SwitchMode::kRamp;
  double ramp_width = 0.05;  // activation over which the bounds go from nominal to the law's
  // kRamp: a joint whose avoidance speed |s_j| is below this (rad/s) has its bound reshaped
  // in proportion, so the bound stays continuous when s_j changes sign (avoidance.hpp).
  double ramp_speed = 0.05;
  // kRamp: the ramp factor rises from 0 to 1 in attack_time at the fastest and falls from 1
  // to 0 in release_time (s), so the bounds stay continuous in time where the activation
  // steps (a receptive field's edge).
  double attack_time = 0.1;
  double release_time = 0.5;
  // kRamp: when a joint's s_j changes sign, its bound keeps the old direction, fading out in
  // release_time, and takes the new one only then (avoidance.hpp SignHold).
  bool sign_hold = true;
  double hysteresis = 0.05;  // kHysteresis: off below threshold − this

  // Minimum-jerk filter and its trajectory time (1.0 s in the released code).
  FilterMode filter = FilterMode::kTarget;
  double trajectory_time = 1.0;  // s

  // The configuration the QP is linearised at: the integrator's commanded q (default; then
  // the commands provably respect the joint limits) or the measured q.
  bool linearize_at_measured = false;

  SolverKind solver = SolverKind::kActiveSet;
  IpoptOptions ipopt = IpoptOptions::Released();

  ReferenceParams reference;
};

}  // namespace ppsbed::core::control
