// Bad input to the controller: clear errors naming what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/control/control_config.hpp"
#include "core/control/controller.hpp"
#include "test_support.hpp"

namespace ppsbed::core::control {
namespace {

using ::testing::HasSubstr;

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ControllerBadInput, NanTargetIsAnError) {
  ReachingController c(testing::icub(), ControllerParams{});
  const std::string msg =
      errorOf([&] { c.setTarget(0.0, Eigen::Vector3d(-0.3, std::nan(""), 0.1)); });
  EXPECT_THAT(msg, HasSubstr("target"));
  EXPECT_THAT(msg, HasSubstr("finite"));
  ControllerParams p;
  p.reference.p_RD.z() = std::nan("");
  EXPECT_THAT(errorOf([&] { ReachingController bad(testing::icub(), p); }),
              HasSubstr("control.reference.target"));
  ReferenceParams w;
  w.kind = ReferenceKind::kWaypoints;
  EXPECT_THAT(errorOf([&] { c.setReference(0.0, w); }), HasSubstr("waypoints"));
  w.waypoints = {{1.0, Eigen::Vector3d::Zero()}, {0.5, Eigen::Vector3d::Zero()}};
  EXPECT_THAT(errorOf([&] { c.setReference(0.0, w); }), HasSubstr("sorted"));
}

TEST(ControllerBadInput, NegativeGainsAreErrors) {
  struct Case {
    const char* key;
    void (*set)(ControllerParams&);
  };
  const Case cases[] = {
      {"control.avoidance_gain", [](ControllerParams& p) { p.avoidance_gain = -0.1; }},
      {"control.orientation_weight", [](ControllerParams& p) { p.orientation_weight = -1.0; }},
      {"control.position_weight", [](ControllerParams& p) { p.position_weight = 0.0; }},
      {"control.damping", [](ControllerParams& p) { p.damping = -1e-4; }},
      {"control.trajectory_time", [](ControllerParams& p) { p.trajectory_time = 0.0; }},
      {"control.T_S", [](ControllerParams& p) { p.T_S = -0.02; }},
      {"control.max_joint_velocity", [](ControllerParams& p) { p.max_joint_velocity = 0.0; }},
      {"control.activation_threshold", [](ControllerParams& p) { p.activation_threshold = 2.0; }},
      {"control.reference.circle_radius",
       [](ControllerParams& p) { p.reference.circle_radius = -0.08; }},
  };
  for (const Case& k : cases) {
    ControllerParams p;
    k.set(p);
    const std::string msg = errorOf([&] { ReachingController c(testing::icub(), p); });
    EXPECT_THAT(msg, HasSubstr(k.key)) << msg;
  }
}

// The iCub URDF with one frame removed (its link and the fixed joint holding it).
std::string urdfWithout(const std::string& frame) {
  std::ifstream in(PPSBED_SOURCE_DIR "/models/icub/icub_upper_body.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  // Erases the element starting with `open` (self-closing, or up to `close`).
  auto erase = [&](const std::string& open, const std::string& close) {
    const size_t a = xml.find(open);
    if (a == std::string::npos) return false;
    const size_t gt = xml.find('>', a);
    const size_t end = xml[gt - 1] == '/' ? gt + 1 : xml.find(close, a) + close.size();
    xml.erase(a, end - a);
    return true;
  };
  EXPECT_TRUE(erase("<link name=\"" + frame + "\"", "</link>"));
  EXPECT_TRUE(erase("<joint name=\"" + frame + "_fixed_joint\"", "</joint>"));
  return xml;
}

TEST(ControllerBadInput, ChainWithoutTheNamedFramesIsAnError) {
  for (const std::string frame : {"l_forearm_skin", "l_hand_ee"}) {
    const kinematics::RobotModel robot = kinematics::loadUrdfString(
        urdfWithout(frame), "icub_without_" + frame, PPSBED_SOURCE_DIR "/models/icub");
    const std::string msg = errorOf([&] { ReachingController c(robot, ControllerParams{}); });
    EXPECT_THAT(msg, HasSubstr("no frame '" + frame + "'")) << msg;
    EXPECT_THAT(msg, HasSubstr("icub_without_" + frame)) << msg;
  }
}

TEST(ControllerBadInput, ResetWithABadConfigurationIsAnError) {
  ReachingController c(testing::icub(), ControllerParams{});
  EXPECT_THAT(errorOf([&] { c.reset(0.0, Eigen::VectorXd::Zero(7)); }), HasSubstr("10 joints"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10);
  q[2] = std::nan("");
  EXPECT_THAT(errorOf([&] { c.reset(0.0, q); }), HasSubstr("finite"));
}

TEST(ControllerBadInput, YamlErrorsNameFileAndKey) {
  const auto schema = controllerSchema();
  auto load = [&](const std::string& text) {
    const YAML::Node resolved = config::resolve(*schema, YAML::Load(text), "scene.yaml");
    return controllerParamsFromYaml(resolved, "scene.yaml");
  };
  std::string msg = errorOf([&] { load("avoidance: {gain: -1}"); });
  EXPECT_THAT(msg, HasSubstr("scene.yaml"));
  EXPECT_THAT(msg, HasSubstr("avoidance.gain"));
  msg = errorOf([&] { load("avoidence: {gain: 0.1}"); });
  EXPECT_THAT(msg, HasSubstr("avoidance"));  // did you mean
  msg = errorOf([&] { load("reference: {target: [0.1, .nan, 0]}"); });
  EXPECT_THAT(msg, HasSubstr("reference.target"));
  msg = errorOf([&] { load("reference: {kind: waypoints}"); });
  EXPECT_THAT(msg, HasSubstr("scene.yaml: control.reference.waypoints"));
  msg = errorOf([&] { load("solver: qpOASES"); });
  EXPECT_THAT(msg, HasSubstr("solver"));
}

}  // namespace
}  // namespace ppsbed::core::control
