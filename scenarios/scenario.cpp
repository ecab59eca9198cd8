#include "scenarios/scenario.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/control/control_config.hpp"
#include "core/input/files.hpp"
#include "core/kinematics/head.hpp"
#include "core/perception/keypoints/keypoints_config.hpp"
#include "core/perception/stereo/stereo_config.hpp"
#include "core/pps/config.hpp"
#include "core/robot/profile_apply.hpp"
#include "sim/human/motion.hpp"

namespace ppsbed::scenarios {
namespace cfg = core::config;
using cfg::Bool;
using cfg::Double;
using cfg::Int;
using cfg::Map;
using cfg::OpenMap;
using cfg::String;
using cfg::Vector;

namespace {
constexpr double kDeg = M_PI / 180.0;

// A copy of a map schema without some of its fields (the scenario sets them elsewhere).
cfg::NodePtr without(const cfg::NodePtr& map, std::initializer_list<const char*> drop) {
  auto copy = std::make_shared<cfg::Node>(*map);
  std::erase_if(copy->fields, [&](const auto& f) {
    for (const char* d : drop)
      if (f.first == d) return true;
    return false;
  });
  return copy;
}

// The controller's schema, with `avoidance` as the on/off switch the regression relies on
// and the avoidance gains under `avoidance_params`.
cfg::NodePtr controlSchema() {
  auto copy = std::make_shared<cfg::Node>(*core::control::controllerSchema());
  for (auto& [name, node] : copy->fields)
    if (name == "avoidance") {
      name = "avoidance_params";
      node = std::make_shared<cfg::Node>(*node);
      node->description = "avoidance gains (V_C, damping, activation threshold)";
    }
  copy->fields.insert(copy->fields.begin(),
                      {"avoidance", Bool(true,
                                         "reshape the velocity bounds from the PPS (false: the "
                                         "same run with the bounds never reshaped)")});
  return copy;
}

cfg::NodePtr keypointValenceMap() {
  return cfg::NamedMap(
      {core::kKeypointNames.begin(), core::kKeypointNames.end()},
      Double(0.0, "valence θ of this keypoint's obstacle", -1.0, 1.0),
      "valence per keypoint (head, l_hand, r_hand, l_elbow, ...); unnamed ones are 0");
}
cfg::NodePtr robotSchema() {
  return Map(
      {{"urdf",
        String("", "robot URDF (empty: the repository's models/icub/icub_upper_body.urdf)")},
       {"profile", cfg::Optional(String("",
                                        "robot profile: a name in models/robots (icub, "
                                        "icub_models) or a .yaml file; absent: icub"))},
       {"package_path", cfg::Optional(String("",
                                             "folders searched for the URDF's package:// meshes, "
                                             "':'-separated, relative to this file; before "
                                             "$PPSBED_PACKAGE_PATH and $ROS_PACKAGE_PATH"))},
       {"position", Vector({0.0, 0.0, 0.6}, "X_WR: the root frame's origin in the world (m)", 3)},
       {"initial_joints_deg", OpenMap(Double(0.0, "joint value (deg)"),
                                      "start configuration by joint: the URDF's name or "
                                      "the role's in the robot profile (l_elbow, "
                                      "neck_pitch); unnamed joints at 0 (clamped to "
                                      "limits)")},
       {"head", Map({{"neck_pitch_deg", Double(0.0, "neck pitch (deg)")},
                     {"neck_roll_deg", Double(0.0, "neck roll (deg)")},
                     {"neck_yaw_deg", Double(0.0, "neck yaw (deg)")},
                     {"eyes_tilt_deg", Double(0.0, "eyes tilt (deg)")},
                     {"version_deg", Double(0.0, "eye version (deg)")},
                     {"vergence_deg", Double(0.0, "eye vergence (deg)", 0.0, 50.0)}},
                    "fixed gaze of the run")}});
}

cfg::NodePtr perceptionSchema() {
  return Map(
      {{"keypoints", String("blazepose",
                            "blazepose (render → network → stereo), oracle2d (true 2D "
                            "keypoints → stereo) or oracle (true 3D keypoints, no rendering)",
                            {"blazepose", "oracle2d", "oracle"})},
       {"profile", String("near_field",
                          "camera perception: near_field (the keys below) or paper (the "
                          "paper's: hand at the wrist, window mean, its limb rules, no "
                          "plausibility stage); scenarios/perception_profile.hpp",
                          {"near_field", "paper"})},
       {"latency_s", Double(0.033, "perception latency in sim time (s)", 0.0, 2.0)},
       {"valence", keypointValenceMap()},
       {"obstacle_radius_m", Double(0.035, "radius of every obstacle sphere (m)", 0.0, 0.5)},
       {"hold_s",
        Double(0.2, "keep the last obstacles this long without new input (s)", 0.0, 10.0)},
       {"oracle",
        Map({{"noise_m", Double(0.0, "σ of the Gaussian 3D noise per axis (m)", 0.0, 1.0)},
             {"dropout",
              Double(0.0, "probability that a keypoint is missed in a frame", 0.0, 1.0)}},
            "the oracle backend (true 3D keypoints)")},
       {"pose", without(core::keypoints::keypointsSchema(), {"backend", "latency_s"})},
       {"stereo", core::stereo::stereoSchema()}});
}

cfg::NodePtr renderSchema() {
  return Map({{"width", Int(320, "image width (px)", 16, 4096)},
              {"height", Int(240, "image height (px)", 16, 4096)},
              {"fx", Double(257.34, "focal length (px)", 1.0, 1e5)},
              {"fy", Double(257.34, "focal length (px)", 1.0, 1e5)},
              {"cx", Double(160.0, "principal point (px)")},
              {"cy", Double(120.0, "principal point (px)")},
              {"table", Bool(true, "a table between robot and human")},
              {"table_height", Double(0.75, "table top height above the floor (m)", 0.1, 2.0)},
              {"table_centre", Vector({-0.55, 0.0}, "table centre (x, y) in the world (m)", 2)},
              {"table_size", Vector({0.40, 1.0}, "table depth (x) and width (y) (m)", 2)}});
}

}  // namespace

cfg::NodePtr scenarioSchema() {
  static const cfg::NodePtr schema = Map({
      {"name", cfg::Name("scenario", "a short name for logs and the catalogue")},
      {"description", String("", "what the scenario shows")},
      {"duration_s", Double(10.0, "simulated time (s)", 0.0, 3600.0)},
      {"seed", Int(1, "seed of every random stream of the run", 0, 4294967295.0)},
      {"parallel",
       Bool(true,
            "worker threads: each camera frame's keypoints and disparity beside the simulation, "
            "and each control period's clearances and log row (same outputs, less wall time)")},
      {"rates",
       Map({{"physics_hz", Double(1000.0, "physics step rate (Hz)", 100.0, 10000.0)},
            {"control_hz",
             Double(50.0, "control and PPS rate (Hz); must divide physics_hz", 1.0, 1000.0)},
            {"camera_hz", Double(30.0, "camera frame rate (Hz)", 1.0, 240.0)}})},
      {"robot", robotSchema()},
      {"human", sim::human::humanSchema()},
      {"perception", perceptionSchema()},
      {"render", renderSchema()},
      {"pps", core::pps::ppsConfigSchema()},
      {"control", controlSchema()},
      {"safety",
       Map({{"human_speed", Double(1.6, "v_h, human approach speed (m/s; ISO 13855)", 0.0, 10.0)},
            {"reaction_time", Double(0.1, "T_r, sensing and reaction time (s)", 0.0, 10.0)},
            {"stopping_time", Double(0.3, "T_s, robot stopping time (s)", 0.0, 10.0)},
            {"detection_capability",
             Double(0.040, "d, detection capability (m); C = 8 (d − 0.014)", 0.014, 0.040)},
            {"sensing_uncertainty",
             Double(0.035, "Z_d, position uncertainty of the human (m)", 0.0, 1.0)},
            {"robot_uncertainty",
             Double(0.010, "Z_r, position uncertainty of the robot (m)", 0.0, 1.0)}},
           "ISO/TS 15066 speed-and-separation monitoring")},
      {"output", Map({{"video", Bool(false, "write video.mp4 of the left camera with overlays")}})},
  });
  return schema;
}

YAML::Node section(const Scenario& s, const std::string& dotted_key) {
  YAML::Node n = s.resolved;
  std::size_t start = 0;
  while (start <= dotted_key.size()) {
    const auto dot = dotted_key.find('.', start);
    const std::string key =
        dotted_key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    n.reset(n[key]);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return n;
}

namespace {

[[noreturn]] void fail(const Scenario& s, const std::string& key, const std::string& what) {
  throw cfg::ConfigError(s.file + ": key '" + key + "': " + what);
}

void parseRates(const YAML::Node& r, Scenario& s) {
  const double physics_hz = r["physics_hz"].as<double>();
  const double control_hz = r["control_hz"].as<double>();
  const double camera_hz = r["camera_hz"].as<double>();
  s.physics_dt = 1.0 / physics_hz;
  const double ratio = physics_hz / control_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9)
    fail(s, "rates.control_hz",
         "must divide rates.physics_hz (" + std::to_string(physics_hz) + ")");
  s.control_every = static_cast<int>(std::round(ratio));
  s.camera_every = std::max(1, static_cast<int>(std::round(physics_hz / camera_hz)));
}

void parseRobot(const YAML::Node& robot, Scenario& s) {
  const std::string profile = robot["profile"].as<std::string>("icub");
  s.profile = core::robot::loadRobotProfile(
      core::robot::profilePath(profile, s.base_dir, s.file + ": key 'robot.profile'"));
  const std::string urdf = robot["urdf"].as<std::string>();
  if (urdf.empty() && !s.profile.urdf.empty()) {
    if (!ppsbed::core::input::pathExists(s.profile.urdf))
      fail(s, "robot.profile", "profile's urdf '" + s.profile.urdf + "' does not exist");
    s.urdf_path = s.profile.urdf;
  } else if (urdf.empty()) {
    s.urdf_path = std::string(PPSBED_SOURCE_DIR) + "/models/icub/icub_upper_body.urdf";
  } else {
    std::filesystem::path p(urdf);
    if (p.is_relative()) p = std::filesystem::path(s.base_dir) / p;
    if (!ppsbed::core::input::pathExists(p))
      fail(s, "robot.urdf", "file '" + p.string() + "' does not exist");
    s.urdf_path = p.lexically_normal().string();
  }
  std::vector<std::string> packages;
  const std::string folders = robot["package_path"].as<std::string>("");
  for (std::size_t at = 0, end = 0; at <= folders.size(); at = end + 1) {
    end = std::min(folders.find(':', at), folders.size());
    if (end > at) packages.push_back(folders.substr(at, end - at));
  }
  s.urdf_options.package_path =
      core::kinematics::makePackagePath(packages, "robot.package_path", s.base_dir, false);
  const auto more =
      core::kinematics::makePackagePath(s.profile.package_path, "the profile's package_path", "/");
  s.urdf_options.package_path.roots.insert(s.urdf_options.package_path.roots.end(),
                                           more.roots.begin(), more.roots.end());
  const YAML::Node pos = robot["position"];
  s.X_WR = Eigen::Translation3d(pos[0].as<double>(), pos[1].as<double>(), pos[2].as<double>());
  for (const auto& kv : robot["initial_joints_deg"])
    s.initial_joints[kv.first.as<std::string>()] = kv.second.as<double>() * kDeg;
  const YAML::Node head = robot["head"];
  int i = 0;
  for (const char* k : {"neck_pitch_deg", "neck_roll_deg", "neck_yaw_deg", "eyes_tilt_deg",
                        "version_deg", "vergence_deg"})
    s.head[i++] = head[k].as<double>() * kDeg;
}

void parsePerception(const YAML::Node& perception, Scenario& s) {
  const std::string mode = perception["keypoints"].as<std::string>();
  s.perception = mode == "blazepose"  ? PerceptionMode::kBlazePose
                 : mode == "oracle2d" ? PerceptionMode::kOracle2D
                                      : PerceptionMode::kOracle;
  s.latency_s = perception["latency_s"].as<double>();
  s.perception_profile = perception["profile"].as<std::string>();
  for (const auto& kv : perception["valence"]) {
    const std::string name = kv.first.as<std::string>();
    const auto k = core::keypointFromName(name);
    if (!k) {
      std::vector<std::string> names(core::kKeypointNames.begin(), core::kKeypointNames.end());
      std::string msg = "unknown keypoint";
      if (auto m = cfg::closestMatch(name, names)) msg += " (did you mean '" + *m + "'?)";
      fail(s, "perception.valence." + name, msg);
    }
    s.valence[static_cast<int>(*k)] = kv.second.as<double>();
  }
  if (perception["stereo"]["skeleton"]["valence"].size() > 0)
    fail(s, "perception.stereo.skeleton.valence", "set valences once, under perception.valence");
  s.obstacle_radius_m = perception["obstacle_radius_m"].as<double>();
  s.obstacle_hold_s = perception["hold_s"].as<double>();
  s.oracle_noise_m = perception["oracle"]["noise_m"].as<double>();
  s.oracle_dropout = perception["oracle"]["dropout"].as<double>();
}

// A scenario sets its obstacles' hold time and radius once, under perception (hold_s,
// obstacle_radius_m), for camera and oracle perception alike: the stereo skeleton's own
// keys would be overridden by them, so setting those is an error, and the resolved document
// (config.yaml) shows the values in use.
void oneHoldAndRadius(const YAML::Node& given, Scenario& s) {
  // A missing key of a const node is invalid: look into maps only.
  const auto child = [](const YAML::Node& n, const char* key) {
    return n.IsDefined() && n.IsMap() ? n[key] : YAML::Node();
  };
  const YAML::Node skeleton = child(child(child(given, "perception"), "stereo"), "skeleton");
  // A run's config.yaml (replayed) has them, equal to the scenario's: only another value fails.
  const auto differs = [&](const char* key, double used) {
    return skeleton.IsDefined() && skeleton.IsMap() && skeleton[key] &&
           skeleton[key].as<double>() != used;
  };
  if (differs("hold_time_s", s.obstacle_hold_s))
    fail(s, "perception.stereo.skeleton.hold_time_s",
         "set the hold time once, under perception.hold_s");
  if (differs("obstacle_radius_m", s.obstacle_radius_m))
    fail(s, "perception.stereo.skeleton.obstacle_radius_m",
         "set the radius once, under perception.obstacle_radius_m");
  YAML::Node perception = s.resolved["perception"];  // the scalars as written, not re-printed
  perception["stereo"]["skeleton"]["hold_time_s"] = YAML::Clone(perception["hold_s"]);
  perception["stereo"]["skeleton"]["obstacle_radius_m"] =
      YAML::Clone(perception["obstacle_radius_m"]);
}

// The controller reads its own schema: hand it the section with `avoidance` restored to the
// gains it expects.
void parseControl(const YAML::Node& r, Scenario& s) {
  YAML::Node control = YAML::Clone(r);
  s.avoidance = control["avoidance"].as<bool>();
  control["avoidance"] = control["avoidance_params"];
  control.remove("avoidance_params");
  s.control = core::control::controllerParamsFromYaml(control, s.file, "control");
  if (std::abs(s.control.T_S - s.control_every * s.physics_dt) > 1e-9)
    fail(s, "control.T_S",
         "must equal 1 / rates.control_hz (" + std::to_string(s.control_every * s.physics_dt) +
             " s)");
}

void parseSafety(const YAML::Node& safety, Scenario& s) {
  s.safety.human_speed = safety["human_speed"].as<double>();
  s.safety.reaction_time = safety["reaction_time"].as<double>();
  s.safety.stopping_time = safety["stopping_time"].as<double>();
  s.safety.detection_capability = safety["detection_capability"].as<double>();
  s.safety.sensing_uncertainty = safety["sensing_uncertainty"].as<double>();
  s.safety.robot_uncertainty = safety["robot_uncertainty"].as<double>();
}

// The eyes' intrinsics: render.* where the file or --set gives them, else the robot
// profile's (cameras.intrinsics), which then go into the resolved document so that
// config.yaml replays the run; the schema's defaults where neither does.
void cameraIntrinsics(const YAML::Node& given, Scenario& s) {
  YAML::Node render = s.resolved["render"];
  if (const auto& k = s.profile.intrinsics) {
    const std::array<std::pair<const char*, double>, 6> values = {{{"width", k->width},
                                                                   {"height", k->height},
                                                                   {"fx", k->fx},
                                                                   {"fy", k->fy},
                                                                   {"cx", k->cx},
                                                                   {"cy", k->cy}}};
    for (const auto& [key, v] : values) {
      const bool set = given.IsMap() && given[key].IsDefined();  // an invalid node: not defined
      if (set || render[key].as<double>() == v) continue;        // equal: the document stays as is
      const bool pixels = std::string(key) == "width" || std::string(key) == "height";
      render[key] = pixels ? YAML::Node(static_cast<long>(v)) : cfg::numberNode(v);
    }
  }
  s.camera.width = render["width"].as<int>();
  s.camera.height = render["height"].as<int>();
  s.camera.fx = render["fx"].as<double>();
  s.camera.fy = render["fy"].as<double>();
  s.camera.cx = render["cx"].as<double>();
  s.camera.cy = render["cy"].as<double>();
}

void parseRender(const YAML::Node& render, Scenario& s) {
  s.environment.table = render["table"].as<bool>();
  s.environment.table_height = render["table_height"].as<double>();
  s.environment.table_centre_xy = {render["table_centre"][0].as<double>(),
                                   render["table_centre"][1].as<double>()};
  s.environment.table_size_xy = {render["table_size"][0].as<double>(),
                                 render["table_size"][1].as<double>()};
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const cfg::NodePtr schema = scenarioSchema();
  YAML::Node doc = cfg::loadFile(path);
  if (!doc.IsDefined() || doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) cfg::applyOverride(*schema, doc, o);
  Scenario s;
  s.file = path;
  s.base_dir = std::filesystem::path(path).parent_path().string();
  if (s.base_dir.empty()) s.base_dir = ".";
  s.resolved = cfg::resolve(*schema, doc, path);
  const YAML::Node& r = s.resolved;
  s.name = r["name"].as<std::string>();
  s.duration_s = r["duration_s"].as<double>();
  s.seed = r["seed"].as<std::uint64_t>();
  s.parallel = r["parallel"].as<bool>();
  s.video = r["output"]["video"].as<bool>();
  parseRates(r["rates"], s);
  parseRobot(r["robot"], s);
  parsePerception(r["perception"], s);
  parseControl(r["control"], s);
  parseSafety(r["safety"], s);
  parseRender(r["render"], s);
  const YAML::Node& given = doc;  // const: looking a key up adds nothing
  oneHoldAndRadius(given, s);
  const YAML::Node render = given.IsMap() ? given["render"] : YAML::Node();
  cameraIntrinsics(render.IsDefined() ? render : YAML::Node(), s);
  return s;
}

core::kinematics::RobotModel loadRobot(const Scenario& s) {
  core::kinematics::RobotModel m = core::kinematics::loadUrdfFile(s.urdf_path, s.urdf_options);
  core::robot::applyProfile(m, s.profile, s.X_WR);
  return m;
}

namespace {

// The run's joint (its role's name) a robot.initial_joints_deg key names: the URDF's own name
// of a joint the profile maps, else the name as the run's model has it (a role's, or a joint
// the profile does not map). Unknown or fixed: ConfigError naming the key.
const core::kinematics::Joint& namedJoint(const core::kinematics::RobotModel& robot,
                                          const Scenario& s, const std::string& name) {
  const std::string key = "robot.initial_joints_deg." + name;
  const std::string joint = core::robot::jointRole(s.profile, name).value_or(name);
  const auto it = std::find_if(robot.joints.begin(), robot.joints.end(),
                               [&](const core::kinematics::Joint& j) { return j.name == joint; });
  if (it == robot.joints.end()) {
    std::vector<std::string> names = core::robot::profileJointNames(s.profile);
    for (const auto& j : robot.joints) names.push_back(j.name);
    const auto near = cfg::closestMatch(name, names);
    throw cfg::ConfigError(s.file + ": key '" + key + "': expected a joint of " + s.urdf_path +
                           " (its URDF name, or its role's in the robot profile " + s.profile.file +
                           "), got '" + name + "'" +
                           (near ? " (did you mean '" + *near + "'?)" : std::string()));
  }
  if (it->movable_index < 0) throw cfg::ConfigError(s.file + ": key '" + key + "': joint is fixed");
  return *it;
}

// The fixed gaze, on the joints the profile gives; a non-zero angle for a joint it gives
// none (head.joints.<role>: ""): ConfigError naming the key.
void setGaze(const core::kinematics::RobotModel& robot, const Scenario& s, Eigen::VectorXd& q) {
  const std::array<double, 6> values = core::kinematics::headJointValues(
      {s.head[0], s.head[1], s.head[2], s.head[3], s.head[4], s.head[5]});
  for (int k = 0; k < core::robot::kHeadJoints; ++k) {
    const std::string role = core::robot::kHeadRoles[k];
    if (!s.profile.head_joints[k].empty()) {
      q[robot.joints[robot.jointIndex(role)].movable_index] = values[k];
      continue;
    }
    if (values[k] != 0.0)
      throw cfg::ConfigError(s.file + ": key 'robot.head': expected no angle on " + role +
                             " (the robot profile " + s.profile.file +
                             " gives no joint for it: head.joints." + role + " is \"\"), got " +
                             fmt::format("{:g} deg", values[k] / kDeg));
  }
}

}  // namespace

Eigen::VectorXd initialConfiguration(const core::kinematics::RobotModel& robot, const Scenario& s) {
  namespace kin = core::kinematics;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(robot.numPositions());
  for (int k = 0; k < robot.numPositions(); ++k) {
    const kin::Joint& j = robot.joints[robot.movable[k]];
    q0[k] = std::clamp(0.0, j.lower, j.upper);
  }
  std::map<int, std::string> keys;  // movable index → the key that set it
  for (const auto& [name, value] : s.initial_joints) {
    const kin::Joint& j = namedJoint(robot, s, name);
    const auto [it, fresh] = keys.emplace(j.movable_index, name);
    if (!fresh)
      throw cfg::ConfigError(s.file + ": key 'robot.initial_joints_deg." + name +
                             "': expected each joint once, got the joint of key '" + it->second +
                             "' again");
    q0[j.movable_index] = std::clamp(value, j.lower, j.upper);
  }
  setGaze(robot, s, q0);
  return q0;
}

}  // namespace ppsbed::scenarios
