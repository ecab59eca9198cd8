// Bad robot profiles: one ConfigError naming the profile file, the key and what was
// expected, with a "did you mean" where a name is close.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/robot/profile.hpp"

namespace rob = ppsbed::core::robot;
namespace cfg = ppsbed::core::config;
namespace fs = std::filesystem;

namespace {
const char* kSkin =
    "skin: {l_forearm: {link: a}, l_hand: {link: a}, r_forearm: {link: a}, r_hand: {link: a}}\n";

std::string errorOf(const std::string& yaml) {
  const fs::path p = fs::path(testing::TempDir()) / "bad_profile.yaml";
  std::ofstream(p) << yaml;
  try {
    rob::loadRobotProfile(p.string());
  } catch (const cfg::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RobotProfileBadInput, UnknownKeysGetASuggestion) {
  const std::string e =
      errorOf(std::string("name: t\narms: {left: {end_efector: {link: a}}}\n") + kSkin);
  EXPECT_NE(e.find("bad_profile.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("arms.left.end_efector"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'end_effector'"), std::string::npos) << e;
}

TEST(RobotProfileBadInput, EverySkinPartNeedsALink) {
  const std::string e = errorOf("name: t\nskin: {l_forearm: {link: a}}\n");
  EXPECT_NE(e.find("skin.l_hand.link"), std::string::npos) << e;
  EXPECT_NE(e.find("skin.r_hand.link"), std::string::npos) << e;
  EXPECT_NE(e.find("is required"), std::string::npos) << e;
}

TEST(RobotProfileBadInput, LimitsByUnknownRoleOrBackwards) {
  const std::string e = errorOf(std::string("name: t\ncontroller: {limits_deg: {shoulder_pich: "
                                            "[0, 1], elbow: [10, 5]}}\n") +
                                kSkin);
  EXPECT_NE(e.find("2 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.limits_deg.shoulder_pich"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'shoulder_pitch'"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.limits_deg.elbow': expected [lower, upper] with lower < upper"),
            std::string::npos)
      << e;
}

// Limits are by role for both arms; a URDF joint of an arm chain is named with its role.
TEST(RobotProfileBadInput, LimitsByUrdfJointNameNameTheRole) {
  const std::string e = errorOf(
      std::string("name: t\narms: {left: {joints: [tp, tr, ty, sp, sr, sy, my_elbow, wp, wq, "
                  "wy]}}\ncontroller: {limits_deg: {my_elbow: [10, 90]}}\n") +
      kSkin);
  EXPECT_NE(e.find("key 'controller.limits_deg.my_elbow': expected a joint role (both arms), got "
                   "the URDF joint 'my_elbow' (did you mean 'elbow'?)"),
            std::string::npos)
      << e;
}

TEST(RobotProfileBadInput, TaxelsComeFromOneSource) {
  const std::string e = errorOf(
      "name: t\nskin: {l_forearm: {link: a, taxels: t.csv, generate: {density_per_m2: 100}}, "
      "l_hand: {link: a, generate: {density_per_m2: 100, region_min: [0, 0, 0]}}, "
      "r_forearm: {link: a}, r_hand: {link: a, generate: "
      "{density_per_m2: 10, region_min: [0, 0, 0], region_max: [1, -1, 1]}}}\n");
  EXPECT_NE(e.find("skin.l_forearm': give taxels or generate, not both"), std::string::npos) << e;
  EXPECT_NE(e.find("give region_min and region_max together"), std::string::npos) << e;
  EXPECT_NE(e.find("expected below region_max on every axis"), std::string::npos) << e;
  EXPECT_NE(e.find("3 problems"), std::string::npos) << e;
  // A density out of the schema's range is refused by the schema, naming the key.
  const std::string d =
      errorOf("name: t\nskin: {r_forearm: {link: a, generate: {density_per_m2: 0}}}\n");
  EXPECT_NE(d.find("skin.r_forearm.generate.density_per_m2"), std::string::npos) << d;
}

TEST(RobotProfileBadInput, ArmJointListsHaveTenNames) {
  const std::string e =
      errorOf(std::string("name: t\narms: {right: {joints: [a, b, c]}}\n") + kSkin);
  EXPECT_NE(e.find("arms.right.joints': expected 10 joint names, got 3"), std::string::npos) << e;
}

TEST(RobotProfileBadInput, UnknownPartsAndProfiles) {
  const std::string e = errorOf(std::string("name: t\nparts: {l_hnd: [a]}\n") + kSkin);
  EXPECT_NE(e.find("parts.l_hnd': unknown robot part (did you mean 'l_hand'?)"), std::string::npos)
      << e;
  try {
    rob::profilePath("icb", "/x", "scenario.yaml: key 'robot.profile'");
    FAIL();
  } catch (const cfg::ConfigError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("robot.profile"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown robot profile 'icb' (did you mean 'icub'?)"), std::string::npos) << m;
  }
}
