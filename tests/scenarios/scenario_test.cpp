// What a scenario takes from its robot profile (scenarios/scenario.hpp): the eyes'
// intrinsics (render.* where the scenario sets them), joint names of either kind in
// robot.initial_joints_deg, and the gaze on the joints the profile gives. Bad input of these
// beside the good: each one ConfigError naming the key.
#include "scenarios/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "core/config/schema.hpp"

namespace sc = ppsbed::scenarios;
using ppsbed::core::config::ConfigError;

namespace {
constexpr double kDeg = M_PI / 180.0;
const std::string kSource = PPSBED_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::string replaced(std::string text, const std::string& pattern, const std::string& with) {
  const std::string out = std::regex_replace(text, std::regex(pattern), with);
  EXPECT_NE(out, text) << pattern;
  return out;
}
// models/robots/icub.yaml with one pattern replaced, as a file in the temp dir (its urdf key
// then points at the repository's URDF by absolute path).
std::string icubProfileWith(const std::string& pattern, const std::string& with,
                            const std::string& name) {
  std::string t = slurp(kSource + "/models/robots/icub.yaml");
  t = replaced(t, "urdf: \\.\\./icub/", "urdf: " + kSource + "/models/icub/");
  return write(name, replaced(t, pattern, with));
}
std::string staticReach() { return kSource + "/scenarios/static_reach.yaml"; }
std::string errorOf(const std::vector<std::string>& sets) {
  try {
    const sc::Scenario s = sc::loadScenario(staticReach(), sets);
    sc::initialConfiguration(sc::loadRobot(s), s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
double jointValue(const sc::Scenario& s, const std::string& joint) {
  const auto robot = sc::loadRobot(s);
  return sc::initialConfiguration(robot, s)[robot.joints[robot.jointIndex(joint)].movable_index];
}
}  // namespace

TEST(ScenarioProfile, TheIcubProfileGivesTodaysIntrinsicsAndLeavesTheDocumentAlone) {
  const sc::Scenario s = sc::loadScenario(staticReach());
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_EQ(s.camera.height, 240);
  EXPECT_EQ(s.camera.fx, 257.34);
  EXPECT_EQ(s.camera.fy, 257.34);
  EXPECT_EQ(s.camera.cx, 160.0);
  EXPECT_EQ(s.camera.cy, 120.0);
  // config.yaml's render section: the schema's defaults as they were written before.
  EXPECT_EQ(ppsbed::core::config::toYaml(s.resolved["render"]),
            ppsbed::core::config::toYaml(ppsbed::core::config::resolve(
                *sc::scenarioSchema(), YAML::Load("{}"), "x")["render"]));
}

TEST(ScenarioProfile, TheProfilesIntrinsicsApplyUnlessTheScenarioSetsThem) {
  const std::string p = icubProfileWith(
      "intrinsics: \\{[^}]*\\}",
      "intrinsics: {width: 200, height: 160, fx: 180.5, fy: 170.25, cx: 95.5, cy: 80}", "k.yaml");
  const sc::Scenario s = sc::loadScenario(staticReach(), {"robot.profile=" + p});
  EXPECT_EQ(s.camera.width, 200);
  EXPECT_EQ(s.camera.height, 160);
  EXPECT_EQ(s.camera.fx, 180.5);
  EXPECT_EQ(s.camera.fy, 170.25);
  EXPECT_EQ(s.camera.cx, 95.5);
  EXPECT_EQ(s.camera.cy, 80.0);
  // The resolved document (config.yaml) carries them: it replays the same cameras.
  const sc::Scenario replay =
      sc::loadScenario(write("replay.yaml", ppsbed::core::config::toYaml(s.resolved)));
  EXPECT_EQ(replay.camera.width, 200);
  EXPECT_EQ(replay.camera.fy, 170.25);
  EXPECT_EQ(replay.camera.cx, 95.5);
  const sc::Scenario o =
      sc::loadScenario(staticReach(), {"robot.profile=" + p, "render.width=256", "render.fx=300"});
  EXPECT_EQ(o.camera.width, 256);
  EXPECT_EQ(o.camera.fx, 300.0);
  EXPECT_EQ(o.camera.height, 160);
  EXPECT_EQ(o.camera.fy, 170.25);
}

// The URDF's own joint name (a copy of the iCub whose left elbow joint is l_elbow_joint) or
// the role's: both name the joint that plays l_elbow.
TEST(ScenarioProfile, InitialJointsByTheUrdfsNameOrTheRoles) {
  std::string urdf = slurp(kSource + "/models/icub/icub_upper_body.urdf");
  urdf = replaced(urdf, "<joint name=\"l_elbow\"", "<joint name=\"l_elbow_joint\"");
  urdf = replaced(urdf, "filename=\"meshes/", "filename=\"" + kSource + "/models/icub/meshes/");
  const std::string u = write("elbow_joint.urdf", urdf);
  const std::string p = icubProfileWith("l_shoulder_yaw, l_elbow,",
                                        "l_shoulder_yaw, l_elbow_joint,", "elbow_joint.yaml");
  const std::string file = write("elbow.yaml", "robot: {urdf: " + u + ", profile: " + p + "}\n");
  auto elbow = [&](const std::string& key) {
    const sc::Scenario s = sc::loadScenario(file, {"robot.initial_joints_deg." + key + "=50"});
    return jointValue(s, "l_elbow");
  };
  EXPECT_NEAR(elbow("l_elbow_joint"), 50 * kDeg, 1e-12);
  EXPECT_NEAR(elbow("l_elbow"), 50 * kDeg, 1e-12);
  auto error = [&](const std::vector<std::string>& sets) {
    try {
      const sc::Scenario s = sc::loadScenario(file, sets);
      sc::initialConfiguration(sc::loadRobot(s), s);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = error({"robot.initial_joints_deg.l_elbow_jiont=50"});
  EXPECT_NE(unknown.find("key 'robot.initial_joints_deg.l_elbow_jiont': expected a joint of "),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("elbow_joint.urdf (its URDF name, or its role's in the robot profile "),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("(did you mean 'l_elbow_joint'?)"), std::string::npos) << unknown;
  const std::string twice =
      error({"robot.initial_joints_deg.l_elbow_joint=50", "robot.initial_joints_deg.l_elbow=60"});
  EXPECT_NE(twice.find("expected each joint once"), std::string::npos) << twice;
}

// A robot without a neck roll (head.joints.neck_roll: ""): the joint stays where it starts,
// and a gaze that would turn it is refused.
TEST(ScenarioProfile, TheGazeGoesOnlyOnTheJointsTheProfileGives) {
  const std::string p = icubProfileWith("neck_roll: neck_roll", "neck_roll: \"\"", "no_roll.yaml");
  const sc::Scenario s = sc::loadScenario(staticReach(), {"robot.profile=" + p});
  EXPECT_EQ(jointValue(s, "neck_roll"), 0.0);
  EXPECT_NE(jointValue(s, "neck_pitch"), 0.0);  // static_reach looks down
  const std::string e = errorOf({"robot.profile=" + p, "robot.head.neck_roll_deg=5"});
  EXPECT_NE(e.find("key 'robot.head': expected no angle on neck_roll (the robot profile " + p +
                   " gives no joint for it: head.joints.neck_roll is \"\"), got 5 deg"),
            std::string::npos)
      << e;
}
