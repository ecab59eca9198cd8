#include "core/robot/profile.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace ppsbed::core::robot {
namespace {
namespace cfg = config;
namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

cfg::NodePtr frameSchema(const std::string& what, const std::string& default_link = "") {
  using namespace cfg;
  return Map({{"link", default_link.empty() ? RequiredString("URDF link of " + what)
                                            : String(default_link, "URDF link of " + what)},
              {"xyz", Vector({0, 0, 0}, "offset from the link's frame (m)", 3)},
              {"rpy_deg", Vector({0, 0, 0}, "rotation from the link's frame (deg, URDF rpy)", 3)}},
             what);
}

cfg::NodePtr skinSchema(const std::string& part) {
  using namespace cfg;
  cfg::NodePtr n = frameSchema("the frame the taxels of " + part + " are given in");
  n->fields.push_back(
      {"taxels", String("",
                        "taxel CSV file (its rows of this part; relative to the profile); "
                        "empty: the PPS model folder's taxels.csv")});
  n->fields.push_back(
      {"generate",
       OptionalMap(
           {{"density_per_m2", RequiredDouble("taxels per square metre", 1.0, 1e6)},
            {"geometry",
             String("collision", "the link's surface to cover", {"collision", "visual"})},
            {"region_min", Optional(Vector({}, "only inside this box: lower corner (m)", 3))},
            {"region_max", Optional(Vector({}, "only inside this box: upper corner (m)", 3))},
            {"max_taxels", Int(500, "at most this many", 1, 10000)}},
           "instead of taxels: spread taxels evenly on the link's surface")});
  return n;
}

cfg::NodePtr armSchema(const std::string& side) {
  using namespace cfg;
  const std::string p = side == "left" ? "l_" : "r_";
  return Map({{"base", String("root_link", "the chain's base link (fixed to the root frame)")},
              {"end_effector",
               frameSchema("the " + side + " hand frame the controller moves", p + "hand_ee")},
              {"joints", List(String("", "URDF joint name"),
                              "the chain's 10 revolute joints base to tip (torso pitch, roll, "
                              "yaw, shoulder pitch, roll, yaw, elbow, wrist prosup, pitch, yaw); "
                              "empty: torso_pitch, ..., " +
                                  p + "wrist_yaw")}},
             "the " + side + " arm's reaching chain");
}

cfg::NodePtr headSchema() {
  using namespace cfg;
  std::vector<std::pair<std::string, NodePtr>> joints;
  for (const char* r : kHeadRoles)
    joints.push_back({r, String(r, std::string("URDF joint playing ") + r + " (\"\": none)")});
  return Map({{"joints", Map(joints,
                             "the gaze joints; l_eye_pan = version + vergence/2, "
                             "r_eye_pan = version - vergence/2")}},
             "the joints that move the cameras");
}

Eigen::Isometry3d offset(const YAML::Node& n, bool& nonzero) {
  const Eigen::Vector3d xyz(n["xyz"][0].as<double>(), n["xyz"][1].as<double>(),
                            n["xyz"][2].as<double>());
  const Eigen::Vector3d rpy(n["rpy_deg"][0].as<double>(), n["rpy_deg"][1].as<double>(),
                            n["rpy_deg"][2].as<double>());
  nonzero = xyz != Eigen::Vector3d::Zero() || rpy != Eigen::Vector3d::Zero();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z() * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y() * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x() * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

FrameSpec frameOf(const YAML::Node& n, const std::string& key) {
  FrameSpec f;
  f.link = n["link"].as<std::string>();
  f.X_LF = offset(n, f.has_offset);
  f.key = key;
  return f;
}

std::string resolvePath(const std::string& p, const std::string& dir) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(dir) / p).lexically_normal().string();
}

Eigen::Vector3d vec3(const YAML::Node& n) {
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

SkinPartProfile skinOf(const YAML::Node& n, const std::string& key, const RobotProfile& p,
                       std::vector<std::string>& problems) {
  SkinPartProfile s;
  s.frame = frameOf(n, key);
  s.taxels = resolvePath(n["taxels"].as<std::string>(), p.dir);
  const YAML::Node g = n["generate"];
  if (!g.IsDefined()) return s;
  if (!s.taxels.empty()) problems.push_back("key '" + key + "': give taxels or generate, not both");
  s.generate = true;
  s.density_per_m2 = g["density_per_m2"].as<double>();
  s.geometry = g["geometry"].as<std::string>();
  s.max_taxels = g["max_taxels"].as<int>();
  const bool lo = g["region_min"].IsDefined(), hi = g["region_max"].IsDefined();
  if (lo != hi)
    problems.push_back("key '" + key + ".generate': give region_min and region_max together");
  if (lo && hi) {
    const Eigen::Vector3d a = vec3(g["region_min"]), b = vec3(g["region_max"]);
    if (!(a.array() < b.array()).all())
      problems.push_back("key '" + key +
                         ".generate.region_min': expected below region_max on "
                         "every axis");
    s.region = Eigen::AlignedBox3d(a, b);
  }
  return s;
}

void readController(const YAML::Node& c, RobotProfile& p, std::vector<std::string>& problems) {
  std::vector<std::string> roles(kArmRoles.begin(), kArmRoles.end());
  for (const auto& kv : c["limits_deg"]) {
    const std::string role = kv.first.as<std::string>();
    const std::string key = "controller.limits_deg." + role;
    if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
      // Limits are by role for both arms, not by URDF joint: say which role a joint plays.
      std::optional<std::string> near;
      for (const ArmProfile& arm : p.arms)
        for (int k = 0; k < kArmJoints; ++k)
          if (arm.joints[k] == role) near = kArmRoles[k];
      const std::string what =
          near ? "expected a joint role (both arms), got the URDF joint '" + role + "'"
               : "unknown joint role";
      if (!near) near = cfg::closestMatch(role, roles);
      problems.push_back("key '" + key + "': " + what +
                         (near ? " (did you mean '" + *near + "'?)"
                               : "; expected one of " + fmt::format("{}", fmt::join(roles, ", "))));
      continue;
    }
    const double lo = kv.second[0].as<double>(), hi = kv.second[1].as<double>();
    if (!(lo < hi))
      problems.push_back("key '" + key + "': expected [lower, upper] with lower < upper");
    p.limits.push_back({role, {lo * kDeg, hi * kDeg}});
  }
  p.shoulder_cables = c["shoulder_cables"].as<bool>();
}

void readParts(const YAML::Node& parts, RobotProfile& p, std::vector<std::string>& problems) {
  std::vector<std::string> names(kPartNames.begin(), kPartNames.end());
  for (const auto& kv : parts) {
    const std::string part = kv.first.as<std::string>();
    if (std::find(names.begin(), names.end(), part) == names.end()) {
      const auto near = cfg::closestMatch(part, names);
      problems.push_back("key 'parts." + part + "': unknown robot part" +
                         (near ? " (did you mean '" + *near + "'?)" : ""));
      continue;
    }
    std::vector<std::string> links;
    for (const auto& l : kv.second) links.push_back(l.as<std::string>());
    p.parts.push_back({part, links});
  }
}

}  // namespace

config::NodePtr robotProfileSchema() {
  using namespace cfg;
  static const NodePtr schema = Map({
      {"name", Name("robot", "a short name of the robot")},
      {"description", String("", "what the profile is for")},
      {"urdf", String("",
                      "the URDF this profile describes (relative to the profile; a "
                      "scenario's robot.urdf overrides it)")},
      {"package_path", List(String("", "folder"),
                            "folders searched for package:// meshes (relative to the profile), "
                            "before ROS_PACKAGE_PATH")},
      {"arms", Map({{"left", armSchema("left")}, {"right", armSchema("right")}})},
      {"head", headSchema()},
      {"cameras",
       Map({{"left", frameSchema("the left camera (OpenCV axes: z optical axis, x right, y down; "
                                 "link 'world': fixed in the world)",
                                 "l_eye_camera")},
            {"right", frameSchema("the right camera", "r_eye_camera")},
            {"intrinsics", OptionalMap({{"width", Int(320, "image width (px)", 16, 4096)},
                                        {"height", Int(240, "image height (px)", 16, 4096)},
                                        {"fx", Double(257.34, "focal length (px)", 1.0, 1e5)},
                                        {"fy", Double(257.34, "focal length (px)", 1.0, 1e5)},
                                        {"cx", Double(160.0, "principal point (px)")},
                                        {"cy", Double(120.0, "principal point (px)")}},
                                       "both eyes (a scenario's render.* keys override)")}})},
      {"skin", Map({{"l_forearm", skinSchema("l_forearm")},
                    {"l_hand", skinSchema("l_hand")},
                    {"r_forearm", skinSchema("r_forearm")},
                    {"r_hand", skinSchema("r_hand")}},
                   "the PPS skin parts")},
      {"controller",
       Map({{"limits_deg",
             OpenMap(Vector({}, "[lower, upper] (deg)", 2),
                     "joint limits by role, for both arms (torso_pitch, shoulder_pitch, elbow, "
                     "..., not URDF joint names), intersected with the URDF's when "
                     "control.real_robot_limits")},
            {"shoulder_cables",
             Bool(true, "the iCub's shoulder cable-length constraints apply to this robot")}})},
      {"parts", OpenMap(List(String("", "URDF link")),
                        "clearance parts (l_hand, l_forearm, l_upper_arm, r_..., torso, head) → "
                        "links; unlisted links are grouped by name")},
  });
  return schema;
}

std::string defaultProfileDir() { return std::string(PPSBED_SOURCE_DIR) + "/models/robots"; }

std::string profilePath(const std::string& name, const std::string& base_dir,
                        const std::string& where) {
  const bool is_path = name.find('/') != std::string::npos ||
                       (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
  if (is_path) return resolvePath(name, base_dir);
  const fs::path p = fs::path(defaultProfileDir()) / (name + ".yaml");
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return p.string();
  std::vector<std::string> known;
  for (fs::directory_iterator it(defaultProfileDir(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") known.push_back(it->path().stem().string());
  std::sort(known.begin(), known.end());
  const auto near = cfg::closestMatch(name, known);
  throw cfg::ConfigError(
      where + ": unknown robot profile " + input::quote(name) +
      (near ? " (did you mean '" + *near + "'?)" : std::string()) +
      "; expected a profile file or one of: " + fmt::format("{}", fmt::join(known, ", ")));
}

RobotProfile loadRobotProfile(const std::string& path) {
  const YAML::Node r = cfg::resolve(*robotProfileSchema(), cfg::loadFile(path), path);
  RobotProfile p;
  p.file = path;
  p.dir = fs::path(path).parent_path().string();
  if (p.dir.empty()) p.dir = ".";
  p.name = r["name"].as<std::string>();
  p.description = r["description"].as<std::string>();
  p.urdf = resolvePath(r["urdf"].as<std::string>(), p.dir);
  for (const auto& d : r["package_path"])
    p.package_path.push_back(resolvePath(d.as<std::string>(), p.dir));
  std::vector<std::string> problems;
  for (int a = 0; a < 2; ++a) {
    const std::string side = a == 0 ? "left" : "right", pre = a == 0 ? "l_" : "r_";
    const YAML::Node n = r["arms"][side];
    ArmProfile& arm = p.arms[a];
    arm.base = n["base"].as<std::string>();
    arm.end_effector = frameOf(n["end_effector"], "arms." + side + ".end_effector");
    for (int k = 0; k < kArmJoints; ++k) arm.joints[k] = (k < 3 ? "" : pre) + kArmRoles[k];
    if (n["joints"].size() > 0) {
      if (n["joints"].size() != static_cast<std::size_t>(kArmJoints))
        problems.push_back(fmt::format("key 'arms.{}.joints': expected {} joint names, got {}",
                                       side, kArmJoints, n["joints"].size()));
      else
        for (int k = 0; k < kArmJoints; ++k) arm.joints[k] = n["joints"][k].as<std::string>();
    }
  }
  for (int k = 0; k < kHeadJoints; ++k)
    p.head_joints[k] = r["head"]["joints"][kHeadRoles[k]].as<std::string>();
  p.cameras[0] = frameOf(r["cameras"]["left"], "cameras.left");
  p.cameras[1] = frameOf(r["cameras"]["right"], "cameras.right");
  if (const YAML::Node k = r["cameras"]["intrinsics"]; k.IsDefined())
    p.intrinsics =
        CameraIntrinsics{k["width"].as<int>(), k["height"].as<int>(), k["fx"].as<double>(),
                         k["fy"].as<double>(), k["cx"].as<double>(),  k["cy"].as<double>()};
  for (int s = 0; s < kNumSkinParts; ++s) {
    const std::string part(kSkinPartNames[s]);
    p.skin[s] = skinOf(r["skin"][part], "skin." + part, p, problems);
  }
  readController(r["controller"], p, problems);
  readParts(r["parts"], p, problems);
  if (problems.size() == 1) throw cfg::ConfigError(path + ": " + problems[0]);
  if (!problems.empty())
    throw cfg::ConfigError(
        fmt::format("{}: {} problems: {}", path, problems.size(), fmt::join(problems, "; ")));
  return p;
}

RobotProfile defaultRobotProfile() { return loadRobotProfile(defaultProfileDir() + "/icub.yaml"); }

std::optional<std::string> jointRole(const RobotProfile& p, const std::string& joint) {
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < kArmJoints; ++k)
      if (p.arms[a].joints[k] == joint)
        return (k < 3 ? "" : std::string(a == 0 ? "l_" : "r_")) + kArmRoles[k];
  for (int k = 0; k < kHeadJoints; ++k)
    if (!joint.empty() && p.head_joints[k] == joint) return std::string(kHeadRoles[k]);
  return std::nullopt;
}

std::vector<std::string> profileJointNames(const RobotProfile& p) {
  std::vector<std::string> names;
  for (const ArmProfile& arm : p.arms)
    names.insert(names.end(), arm.joints.begin(), arm.joints.end());
  for (const std::string& j : p.head_joints)
    if (!j.empty()) names.push_back(j);
  return names;
}

}  // namespace ppsbed::core::robot
