#include "core/control/control_config.hpp"

#include <cmath>

#include "core/control/controller.hpp"

namespace ppsbed::core::control {

using config::Bool;
using config::Double;
using config::Int;
using config::List;
using config::Map;
using config::RequiredDouble;
using config::RequiredVector;
using config::String;
using config::Vector;

namespace {
constexpr double kDeg = M_PI / 180.0;
Eigen::Vector3d vec3(const YAML::Node& n) {
  const auto v = n.as<std::vector<double>>();
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
config::NodePtr avoidanceSchema() {
  return Map({
      {"law", String("normalized",
                     "s = -J_C^T n_C V_C a (paper) or the same direction scaled so that "
                     "V_C is the speed of C along -n_C (normalized)",
                     {"normalized", "paper"})},
      {"gain", Double(1.0,
                      "V_C per unit activation: m/s (normalized) or rad/s per m/rad "
                      "(paper)",
                      0.0, 100.0)},
      {"damping",
       Double(0.02, "rho: regularises s where J_C^T n is small (m/rad; normalized)", 0.0, 1.0)},
      {"activation_threshold", Double(0.2, "a_PPS above which a control point acts", 0.0, 1.0)},
      {"activation_cap", Double(0.0,
                                "cap of a_PPS in the law (0: none, as the paper; boosted parts "
                                "reach 1 + valence)",
                                0.0, 10.0)},
      {"switch", String("ramp",
                        "how the bounds switch on past the threshold: hard (paper), "
                        "ramp (continuous over ramp_width) or hysteresis",
                        {"ramp", "hard", "hysteresis"})},
      {"ramp_width",
       Double(0.05, "activation over which the ramp goes from nominal bounds to the law's", 1e-4,
              1.0)},
      {"ramp_speed_deg", Double(2.865,
                                "ramp: |s_j| below which a joint's bound is reshaped in proportion "
                                "(deg/s; keeps the bound continuous when s_j changes sign)",
                                0.0, 100.0)},
      {"attack_time",
       Double(0.1, "ramp: the shortest time for the ramp factor to rise from 0 to 1 (s)", 0.001,
              10.0)},
      {"release_time",
       Double(0.5, "ramp: the shortest time for the ramp factor to fall from 1 to 0 (s)", 0.001,
              10.0)},
      {"sign_hold",
       Bool(true,
            "ramp: a joint whose s_j turns over keeps its old direction, fading in "
            "release_time, before it takes the new one (no flip of the joint's interval "
            "for a sign change of a few periods)")},
      {"hysteresis",
       Double(0.05, "hysteresis: off below activation_threshold minus this", 0.0, 1.0)},
  });
}

config::NodePtr ipoptSchema() {
  return Map({
      {"tol", Double(1e-3, "Ipopt tol", 1e-14, 1.0)},
      {"constr_viol_tol", Double(1e-6, "Ipopt constr_viol_tol", 1e-14, 1.0)},
      {"acceptable_iter", Int(0, "Ipopt acceptable_iter", 0, 1000)},
      {"mu_strategy", String("adaptive", "Ipopt mu_strategy", {"adaptive", "monotone"})},
      {"max_cpu_time_fraction",
       Double(0.75, "Ipopt max_cpu_time as a fraction of T_S", 0.01, 1000.0)},
      {"nlp_scaling_method", String("gradient-based", "Ipopt nlp_scaling_method",
                                    {"gradient-based", "none", "equilibration-based"})},
      {"hessian_approximation",
       String("limited-memory", "Ipopt hessian_approximation", {"limited-memory", "exact"})},
      {"new_application_per_solve",
       Bool(true, "a new IpoptApplication every control period (released code)")},
  });
}

config::NodePtr referenceSchema() {
  return Map({
      {"kind", String("static", "reference generator", {"static", "circle", "waypoints"})},
      {"target", Vector({-0.3, -0.15, 0.1}, "static target, root frame (m)", 3)},
      {"circle_radius", Double(0.08, "circle radius (m)", 0.0, 1.0)},
      {"circle_frequency", Double(0.27, "circle frequency (Hz)", 0.0, 10.0)},
      {"waypoints",
       List(Map({
                {"t", RequiredDouble("time after the start when it becomes the target (s)", 0.0)},
                {"p", RequiredVector("position, root frame (m)", 3)},
            }),
            "waypoints, sorted by t")},
      {"feedforward", Bool(true,
                           "circle: its motion fed forward to the QP one step ahead (the "
                           "filter smooths only its centre); false: the whole x_d filtered")},
  });
}

}  // namespace

config::NodePtr controllerSchema() {
  return Map(
      {
          {"arm", String("left", "which arm reaches", {"left", "right"})},
          {"T_S", Double(0.020, "control period (s)", 0.001, 1.0)},
          {"use_torso", Bool(false, "control the 3 torso joints too (10 joints instead of 7)")},
          {"lock_torso_roll", Bool(true, "keep torso roll fixed when the torso is controlled")},
          {"max_joint_velocity_deg",
           Double(25.0, "arm joint velocity bound, +- (deg/s; the paper: 25)", 0.1, 200.0)},
          {"torso_max_joint_velocity_deg",
           Double(25.0, "torso joint velocity bound, +- (deg/s)", 0.1, 200.0)},
          {"real_robot_limits", Bool(true,
                                     "intersect the URDF (DH) joint limits with the real robot's "
                                     "(models/icub/README.md)")},
          {"joint_limit_margin_deg",
           Double(0.0, "margin inside every joint limit (deg)", 0.0, 10.0)},
          {"shoulder_cable_constraints", Bool(true, "iCub shoulder cable-length constraints")},
          {"position_weight", Double(1.0, "weight of the position error (1 = metres)", 1e-6, 1e6)},
          {"orientation_weight",
           Double(0.1, "weight of the orientation error (m/rad: 1 rad counts as this many m)", 0.0,
                  1e6)},
          {"damping",
           Double(1e-4, "lambda, joint-velocity damping of the cost (m^2/rad^2)", 1e-12, 1.0)},
          {"orientation",
           Vector({0.0, -0.707 * M_PI, 0.707 * M_PI},
                  "hand orientation target, axis*angle in the root frame (rad); default: palms "
                  "inwards",
                  3)},
          {"track_orientation", Bool(true, "false: position-only task")},
          {"avoidance", avoidanceSchema()},
          {"filter",
           Map({
               {"mode", String("target", "minimum-jerk filter on the target, the velocity, or off",
                               {"target", "velocity", "none"})},
               {"trajectory_time", Double(1.0, "minimum-jerk trajectory time (s)", 0.01, 100.0)},
           })},
          {"linearize_at",
           String("commanded", "configuration the QP is linearised at", {"commanded", "measured"})},
          {"solver", String("active_set", "QP solver", {"active_set", "ipopt"})},
          {"ipopt", ipoptSchema()},
          {"reference", referenceSchema()},
      },
      "reaching controller with whole-arm avoidance");
}

ControllerParams controllerParamsFromYaml(const YAML::Node& n, const std::string& file,
                                          const std::string& key_prefix) {
  ControllerParams p;
  p.arm = n["arm"].as<std::string>() == "right" ? Arm::kRight : Arm::kLeft;
  p.T_S = n["T_S"].as<double>();
  p.use_torso = n["use_torso"].as<bool>();
  p.lock_torso_roll = n["lock_torso_roll"].as<bool>();
  p.max_joint_velocity = n["max_joint_velocity_deg"].as<double>() * kDeg;
  p.torso_max_joint_velocity = n["torso_max_joint_velocity_deg"].as<double>() * kDeg;
  p.real_robot_limits = n["real_robot_limits"].as<bool>();
  p.joint_limit_margin = n["joint_limit_margin_deg"].as<double>() * kDeg;
  p.shoulder_cable_constraints = n["shoulder_cable_constraints"].as<bool>();
  p.position_weight = n["position_weight"].as<double>();
  p.orientation_weight = n["orientation_weight"].as<double>();
  p.damping = n["damping"].as<double>();
  p.use_default_orientation = false;
  p.orientation_axis_angle = vec3(n["orientation"]);
  p.track_orientation = n["track_orientation"].as<bool>();
  p.avoidance_gain = n["avoidance"]["gain"].as<double>();
  p.avoidance_damping = n["avoidance"]["damping"].as<double>();
  p.activation_threshold = n["avoidance"]["activation_threshold"].as<double>();
  p.avoidance_law = n["avoidance"]["law"].as<std::string>() == "paper" ? AvoidanceLaw::kPaper
                                                                       : AvoidanceLaw::kNormalized;
  p.activation_cap = n["avoidance"]["activation_cap"].as<double>();
  const std::string sw = n["avoidance"]["switch"].as<std::string>();
  p.switch_mode = sw == "hard"         ? SwitchMode::kHard
                  : sw == "hysteresis" ? SwitchMode::kHysteresis
                                       : SwitchMode::kRamp;
  p.ramp_width = n["avoidance"]["ramp_width"].as<double>();
  p.hysteresis = n["avoidance"]["hysteresis"].as<double>();
  p.ramp_speed = n["avoidance"]["ramp_speed_deg"].as<double>() * kDeg;
  p.attack_time = n["avoidance"]["attack_time"].as<double>();
  p.release_time = n["avoidance"]["release_time"].as<double>();
  p.sign_hold = n["avoidance"]["sign_hold"].as<bool>();
  const std::string mode = n["filter"]["mode"].as<std::string>();
  p.filter = mode == "velocity" ? FilterMode::kVelocity
             : mode == "none"   ? FilterMode::kNone
                                : FilterMode::kTarget;
  p.trajectory_time = n["filter"]["trajectory_time"].as<double>();
  p.linearize_at_measured = n["linearize_at"].as<std::string>() == "measured";
  p.solver = n["solver"].as<std::string>() == "ipopt" ? SolverKind::kIpopt : SolverKind::kActiveSet;
  const YAML::Node ip = n["ipopt"];
  p.ipopt = IpoptOptions::Released(p.T_S);
  p.ipopt.tol = ip["tol"].as<double>();
  p.ipopt.constr_viol_tol = ip["constr_viol_tol"].as<double>();
  p.ipopt.acceptable_iter = ip["acceptable_iter"].as<int>();
  p.ipopt.mu_strategy = ip["mu_strategy"].as<std::string>();
  p.ipopt.max_cpu_time = ip["max_cpu_time_fraction"].as<double>() * p.T_S;
  p.ipopt.nlp_scaling_method = ip["nlp_scaling_method"].as<std::string>();
  p.ipopt.hessian_approximation = ip["hessian_approximation"].as<std::string>();
  p.ipopt.new_application_per_solve = ip["new_application_per_solve"].as<bool>();
  const YAML::Node r = n["reference"];
  const std::string kind = r["kind"].as<std::string>();
  p.reference.kind = kind == "circle"      ? ReferenceKind::kCircle
                     : kind == "waypoints" ? ReferenceKind::kWaypoints
                                           : ReferenceKind::kStatic;
  p.reference.p_RD = vec3(r["target"]);
  p.reference.circle_radius = r["circle_radius"].as<double>();
  p.reference.circle_frequency = r["circle_frequency"].as<double>();
  p.reference.feedforward = r["feedforward"].as<bool>();
  for (const auto& w : r["waypoints"])
    p.reference.waypoints.push_back({w["t"].as<double>(), vec3(w["p"])});
  try {
    validateParams(p);
  } catch (const ControlError& e) {
    // Messages name "control.<key>"; put the file and the caller's prefix in front.
    std::string msg = e.what();
    if (msg.rfind("control.", 0) == 0) msg = key_prefix + msg.substr(7);
    throw config::ConfigError(file + ": " + msg);
  }
  return p;
}

}  // namespace ppsbed::core::control
