#include "core/robot/profile_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/core/robot/profile_test_util.hpp"

namespace rob = ppsbed::core::robot;
namespace kin = ppsbed::core::kinematics;
namespace cfg = ppsbed::core::config;
namespace fs = std::filesystem;

namespace {

using ppsbed::core::robot::testing_util::icub;
rob::RobotProfile icubProfileWith(const std::string& find, const std::string& replace) {
  return ppsbed::core::robot::testing_util::icubProfileWith(find, replace, "profiles/edited.yaml");
}

bool has(const std::vector<std::string>& problems, const std::string& part) {
  for (const auto& p : problems)
    if (p.find(part) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

TEST(ProfileCheck, TheIcubProfileFitsTheIcub) {
  const auto problems = rob::checkProfile(rob::defaultRobotProfile(), icub());
  EXPECT_TRUE(problems.empty()) << joined(problems);
  EXPECT_NO_THROW(rob::requireProfileFits(rob::defaultRobotProfile(), icub()));
}

TEST(ProfileCheck, MissingLinksAndJointsAreNamedWithASuggestion) {
  const auto p =
      icubProfileWith("end_effector: {link: l_hand_ee}", "end_effector: {link: l_hand_eee}");
  const auto problems = rob::checkProfile(p, icub());
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0],
            "key 'arms.left.end_effector.link': the URDF has no link 'l_hand_eee' (did you "
            "mean 'l_hand_ee'?)");
  // A name far from every link's gets no suggestion.
  const auto far =
      icubProfileWith("end_effector: {link: l_hand_ee}", "end_effector: {link: l_hand_dh_frame}");
  const auto pf = rob::checkProfile(far, icub());
  ASSERT_EQ(pf.size(), 1u) << joined(pf);
  EXPECT_EQ(pf[0], "key 'arms.left.end_effector.link': the URDF has no link 'l_hand_dh_frame'");
  const auto q = icubProfileWith("eyes_tilt: eyes_tilt", "eyes_tilt: eye_tilt");
  const auto pq = rob::checkProfile(q, icub());
  ASSERT_EQ(pq.size(), 1u) << joined(pq);
  EXPECT_EQ(pq[0],
            "key 'head.joints.eyes_tilt': the URDF has no joint 'eye_tilt' (did you mean "
            "'eyes_tilt'?)");
  // A fixed joint where a revolute one is needed.
  const auto f = icubProfileWith("l_eye_pan: l_eye_pan", "l_eye_pan: l_upper_arm_fixed_joint");
  EXPECT_TRUE(has(rob::checkProfile(f, icub()),
                  "key 'head.joints.l_eye_pan': joint 'l_upper_arm_fixed_joint' is fixed"));
}

TEST(ProfileCheck, AChainOfOtherJointsIsShownJointByJoint) {
  const auto p = icubProfileWith("r_shoulder_yaw, r_elbow", "r_elbow, r_shoulder_yaw");
  const auto problems = rob::checkProfile(p, icub());
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_NE(problems[0].find("key 'arms.right.joints': the chain root_link -> r_hand_ee has the "
                             "joints [torso_pitch, torso_roll, torso_yaw, r_shoulder_pitch, "
                             "r_shoulder_roll, r_shoulder_yaw, r_elbow,"),
            std::string::npos)
      << problems[0];
  EXPECT_NE(problems[0].find("expected the profile's [torso_pitch, torso_roll, torso_yaw, "
                             "r_shoulder_pitch, r_shoulder_roll, r_elbow, r_shoulder_yaw,"),
            std::string::npos)
      << problems[0];
}

TEST(ProfileCheck, BaseMustBeFixedToTheRootAndAboveTheHand) {
  const auto moved = icubProfileWith("  left:\n    base: root_link", "  left:\n    base: chest");
  const auto pm = rob::checkProfile(moved, icub());
  EXPECT_TRUE(has(pm,
                  "key 'arms.left.base': link 'chest' is moved by joints [torso_pitch, "
                  "torso_roll, torso_yaw]"))
      << joined(pm);
  const auto off =
      icubProfileWith("end_effector: {link: l_hand_ee}", "end_effector: {link: r_hand_ee}");
  EXPECT_TRUE(has(rob::checkProfile(off, icub()),
                  "key 'arms.left.joints': the chain root_link -> "
                  "r_hand_ee has the joints"));
  const auto below = icubProfileWith("  left:\n    base: root_link", "  left:\n    base: r_hand");
  EXPECT_TRUE(
      has(rob::checkProfile(below, icub()), "'l_hand_ee' does not hang below the base 'r_hand'"));
}

TEST(ProfileCheck, SkinNeedsGeometryToLieOn) {
  // A frame on a body without any geometry: the eyes' tilt link has none, nor do its frames.
  const kin::RobotModel bare = kin::loadUrdfString(
      "<robot name=\"r\"><link name=\"root_link\"><collision><geometry><box size=\"1 1 1\"/>"
      "</geometry></collision></link><link name=\"arm\"/><link name=\"pad\"/>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"root_link\"/><child link=\"arm\"/>"
      "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint><joint name=\"f\" "
      "type=\"fixed\">"
      "<parent link=\"arm\"/><child link=\"pad\"/></joint></robot>",
      "bare.urdf", ".");
  const auto p = icubProfileWith("l_forearm: {link: l_forearm_skin}", "l_forearm: {link: pad}");
  EXPECT_TRUE(has(rob::checkProfile(p, bare),
                  "key 'skin.l_forearm.link': link 'pad' is on a body without geometry"));
  // Generated taxels need the chosen geometry on the link itself; the message names the
  // links of its body that have some.
  const auto g = icubProfileWith("l_hand: {link: l_palm}",
                                 "l_hand: {link: l_palm, generate: {density_per_m2: 1000}}");
  const auto pg = rob::checkProfile(g, icub());
  ASSERT_EQ(pg.size(), 1u) << joined(pg);
  EXPECT_EQ(pg[0],
            "key 'skin.l_hand.generate': link 'l_palm' has no <collision> geometry to "
            "spread taxels on (links of its rigid body that have some: l_hand)");
  const auto t =
      icubProfileWith("r_hand: {link: r_palm}", "r_hand: {link: r_palm, taxels: nope.csv}");
  EXPECT_TRUE(has(rob::checkProfile(t, icub()), "key 'skin.r_hand.taxels': expected a taxel file"));
}

TEST(ProfileCheck, EveryProblemAtOnceInOneError) {
  auto p = icubProfileWith("left: {link: l_eye_camera}", "left: {link: l_eye_cam}");
  p.parts.push_back({"head", {"hed"}});
  p.skin[3].frame.link = "r_plam";
  const auto problems = rob::checkProfile(p, icub());
  EXPECT_EQ(problems.size(), 3u) << joined(problems);
  try {
    rob::requireProfileFits(p, icub());
    FAIL();
  } catch (const cfg::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("edited.yaml does not fit"), std::string::npos) << m;
    EXPECT_NE(m.find("icub_upper_body.urdf: 3 problems:"), std::string::npos) << m;
    EXPECT_NE(m.find("'l_eye_cam' (did you mean 'l_eye_camera'?)"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'parts.head.0': the URDF has no link 'hed' (did you mean 'head'?)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("'r_plam' (did you mean 'r_palm'?)"), std::string::npos) << m;
  }
}

TEST(ProfileCheck, RigidBodiesFollowFixedJointsBothWays) {
  const kin::RobotModel m = icub();
  std::vector<std::string> names;
  for (int l : rob::rigidBodyLinks(m, m.linkIndex("l_palm"))) names.push_back(m.links[l].name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"l_hand", "l_hand_ee", "l_palm"}));
  names.clear();
  for (int l : rob::rigidBodyLinks(m, m.linkIndex("l_shoulder_3")))
    names.push_back(m.links[l].name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"l_shoulder_3", "l_upper_arm"}));
}
