#include <gtest/gtest.h>

#include <fstream>

#include "scenarios/scenario.hpp"

namespace sc = ppsbed::scenarios;
using ppsbed::core::config::ConfigError;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string path = write("bad.yaml", text);
  try {
    sc::loadScenario(path, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioBadInput, UnknownKeyWithSuggestion) {
  const std::string e = errorOf("duraton_s: 3\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos);
  EXPECT_NE(e.find("did you mean 'duration_s'"), std::string::npos);
  const std::string e2 = errorOf("control: {avoidence: false}\n");
  EXPECT_NE(e2.find("did you mean 'avoidance'"), std::string::npos);
}

TEST(ScenarioBadInput, ValueOutOfRange) {
  EXPECT_NE(errorOf("duration_s: -2\n").find("minimum"), std::string::npos);
  EXPECT_NE(errorOf("perception: {valence: {head: 1.5}}\n").find("perception.valence.head"),
            std::string::npos);
  EXPECT_NE(errorOf("perception: {keypoints: orcale}\n").find("did you mean 'oracle'"),
            std::string::npos);
}

TEST(ScenarioBadInput, InconsistentRates) {
  EXPECT_NE(errorOf("rates: {control_hz: 30}\n").find("rates.control_hz"), std::string::npos);
  EXPECT_NE(errorOf("rates: {control_hz: 100}\n").find("control.T_S"), std::string::npos);
}

TEST(ScenarioBadInput, UnknownValenceKeypointAndMissingFiles) {
  EXPECT_NE(errorOf("perception: {valence: {hed: 1.0}}\n").find("did you mean 'head'"),
            std::string::npos);
  EXPECT_NE(errorOf("robot: {urdf: nope.urdf}\n").find("robot.urdf"), std::string::npos);
  EXPECT_THROW(sc::loadScenario("/nonexistent/scenario.yaml"), ConfigError);
}

// The obstacles' hold time and radius are the scenario's (perception.hold_s,
// perception.obstacle_radius_m): the stereo skeleton's own keys, which they override, are an
// error naming the key in use, not a value silently ignored; config.yaml shows what is used.
TEST(ScenarioBadInput, SkeletonHoldAndRadiusAreSetOnceUnderPerception) {
  const std::string hold = errorOf("{}\n", {"perception.stereo.skeleton.hold_time_s=0"});
  EXPECT_NE(hold.find("perception.stereo.skeleton.hold_time_s"), std::string::npos) << hold;
  EXPECT_NE(hold.find("perception.hold_s"), std::string::npos) << hold;
  const std::string radius =
      errorOf("perception: {stereo: {skeleton: {obstacle_radius_m: 0.05}}}\n");
  EXPECT_NE(radius.find("perception.stereo.skeleton.obstacle_radius_m"), std::string::npos)
      << radius;
  EXPECT_NE(radius.find("perception.obstacle_radius_m"), std::string::npos) << radius;
  const auto s = sc::loadScenario(write("hold.yaml", "perception: {hold_s: 0.1}\n"));
  EXPECT_EQ(s.resolved["perception"]["stereo"]["skeleton"]["hold_time_s"].as<double>(), 0.1);
}

TEST(ScenarioBadInput, OverrideOfUnknownKey) {
  const std::string e = errorOf("{}\n", {"control.avoidanse=false"});
  EXPECT_NE(e.find("did you mean 'avoidance'"), std::string::npos);
}

TEST(Scenario, DefaultsAndOverrides) {
  const std::string path = write("ok.yaml", "duration_s: 2\n");
  const sc::Scenario s =
      sc::loadScenario(path, {"control.avoidance=false", "perception.keypoints=oracle", "seed=9"});
  EXPECT_FALSE(s.avoidance);
  EXPECT_EQ(s.perception, sc::PerceptionMode::kOracle);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.control_every, 20);
  EXPECT_DOUBLE_EQ(s.physics_dt, 0.001);
  EXPECT_NEAR(s.control.max_joint_velocity, 25.0 * M_PI / 180, 1e-12);
}
