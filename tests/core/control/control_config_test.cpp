// The YAML schema of the controller: defaults equal ControllerParams' defaults, overrides
// land in the right fields with unit conversion.
#include "core/control/control_config.hpp"
#include "core/control/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ppsbed::core::control {
namespace {

TEST(ControlConfig, DefaultsMatchTheParamsDefaults) {
  const YAML::Node r = config::resolve(*controllerSchema(), YAML::Node(), "none.yaml");
  const ControllerParams y = controllerParamsFromYaml(r, "none.yaml");
  const ControllerParams d;
  EXPECT_EQ(y.arm, d.arm);
  EXPECT_DOUBLE_EQ(y.T_S, d.T_S);
  EXPECT_EQ(y.use_torso, d.use_torso);
  EXPECT_NEAR(y.max_joint_velocity, d.max_joint_velocity, 1e-15);
  EXPECT_DOUBLE_EQ(y.orientation_weight, d.orientation_weight);
  EXPECT_DOUBLE_EQ(y.damping, d.damping);
  EXPECT_DOUBLE_EQ(y.avoidance_gain, d.avoidance_gain);
  EXPECT_DOUBLE_EQ(y.activation_threshold, d.activation_threshold);
  EXPECT_EQ(y.filter, d.filter);
  EXPECT_DOUBLE_EQ(y.trajectory_time, d.trajectory_time);
  EXPECT_EQ(y.solver, d.solver);
  EXPECT_EQ(y.shoulder_cable_constraints, d.shoulder_cable_constraints);
  EXPECT_DOUBLE_EQ(y.ipopt.tol, 1e-3);
  EXPECT_NEAR(y.ipopt.max_cpu_time, 0.75 * 0.020, 1e-15);
  EXPECT_TRUE(y.reference.p_RD.isApprox(d.reference.p_RD));
  // The explicit orientation is the default "palms inwards" rotation.
  const Eigen::AngleAxisd aa(y.orientation_axis_angle.norm(),
                             y.orientation_axis_angle.normalized());
  EXPECT_TRUE(aa.toRotationMatrix().isApprox(defaultHandOrientation(Arm::kLeft), 1e-12));
}

TEST(ControlConfig, ValuesAreConverted) {
  const YAML::Node doc = YAML::Load(
      "arm: right\nuse_torso: true\nmax_joint_velocity_deg: 20\njoint_limit_margin_deg: 2\n"
      "filter: {mode: velocity, trajectory_time: 0.5}\nsolver: ipopt\n"
      "reference: {kind: waypoints, waypoints: [{t: 0, p: [-0.3, 0.15, 0.1]}, "
      "{t: 2, p: [-0.25, 0.1, 0.15]}]}\n");
  const ControllerParams p =
      controllerParamsFromYaml(config::resolve(*controllerSchema(), doc, "s.yaml"), "s.yaml");
  EXPECT_EQ(p.arm, Arm::kRight);
  EXPECT_TRUE(p.use_torso);
  EXPECT_NEAR(p.max_joint_velocity, 20.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(p.joint_limit_margin, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(p.filter, FilterMode::kVelocity);
  EXPECT_DOUBLE_EQ(p.trajectory_time, 0.5);
  EXPECT_EQ(p.solver, SolverKind::kIpopt);
  ASSERT_EQ(p.reference.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(p.reference.waypoints[1].t, 2.0);
  EXPECT_DOUBLE_EQ(p.reference.waypoints[1].p_RD.z(), 0.15);
}

}  // namespace
}  // namespace ppsbed::core::control
