// A robot profile that does not fit, as `ppsbed run` meets it: a camera frame, a gaze joint or
// a skin link the URDF lacks, a taxel file that is missing or malformed, a skin part on a
// link without geometry, a joint name in robot.initial_joints_deg that no joint has. Each:
// exit status 2, one line naming the profile key (or the scenario key), no run.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>

#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {
const std::string kSource = PPSBED_SOURCE_DIR;

// models/robots/icub.yaml with `pattern` replaced, in `dir` (urdf by absolute path).
std::string profileWith(const fs::path& dir, const std::string& pattern, const std::string& with) {
  std::string t = readFile(kSource + "/models/robots/icub.yaml");
  t = std::regex_replace(t, std::regex("urdf: \\.\\./icub/"), "urdf: " + kSource + "/models/icub/");
  const std::string out = std::regex_replace(t, std::regex(pattern), with);
  EXPECT_NE(out, t) << pattern;
  const fs::path p = dir / "profile.yaml";
  std::ofstream(p) << out;
  return p.string();
}

// `ppsbed run static_reach` (oracle, 1 s) with the overrides: exit 2, one line with `expected`.
void expectOneLine(const fs::path& dir, const std::vector<std::string>& sets,
                   const std::string& expected) {
  std::vector<std::string> a = {"run", staticReach(), "--out", (dir / "o").string()};
  for (const std::string& s : shortOracle(1.0)) a.push_back(s);
  for (const std::string& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  const auto r = runPpsbed(a);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, expected)) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "o" / "timeseries.csv"));  // no run (summary.json: "failed")
}
}  // namespace

TEST(RunProfileBadInput, ACameraFrameOrGazeJointTheUrdfLacks) {
  const fs::path d = freshDir("profile_camera");
  expectOneLine(d,
                {"robot.profile=" +
                 profileWith(d, "left: \\{link: l_eye_camera\\}", "left: {link: l_eye_camra}")},
                "key 'cameras.left.link': the URDF has no link 'l_eye_camra' (did you mean "
                "'l_eye_camera'?)");
  const fs::path g = freshDir("profile_gaze");
  expectOneLine(g,
                {"robot.profile=" + profileWith(g, "eyes_tilt: eyes_tilt", "eyes_tilt: eye_tilt")},
                "key 'head.joints.eyes_tilt': the URDF has no joint 'eye_tilt' (did you mean "
                "'eyes_tilt'?)");
}

TEST(RunProfileBadInput, ATaxelFileMissingOrMalformed) {
  const fs::path d = freshDir("profile_taxels_missing");
  expectOneLine(d,
                {"robot.profile=" + profileWith(d, "l_hand: \\{link: l_palm\\}",
                                                "l_hand: {link: l_palm, taxels: nope.csv}")},
                "key 'skin.l_hand.taxels': expected a taxel file, got no file '" +
                    (d / "nope.csv").string() + "'");
  const fs::path m = freshDir("profile_taxels_malformed");
  std::ofstream(m / "t.csv") << "part,id,x,y,z,nx,ny,nz\nl_hand,0,0,0,0,0,0,2\n";
  expectOneLine(m,
                {"robot.profile=" + profileWith(m, "l_hand: \\{link: l_palm\\}",
                                                "l_hand: {link: l_palm, taxels: t.csv}")},
                "key 'skin.l_hand.taxels': " + (m / "t.csv").string() +
                    ":2: columns 'nx,ny,nz': the normal must have unit length");
}

TEST(RunProfileBadInput, ASkinPartOnALinkWithoutGeometry) {
  const fs::path d = freshDir("profile_skin_geometry");
  expectOneLine(d,
                {"robot.profile=" + profileWith(d, "l_hand: \\{link: l_palm\\}",
                                                "l_hand: {link: l_palm, generate: "
                                                "{density_per_m2: 1000, geometry: visual}}")},
                "key 'skin.l_hand.generate': link 'l_palm' has no <visual> geometry to spread "
                "taxels on (links of its rigid body that have some: l_hand)");
}

TEST(RunProfileBadInput, AnInitialJointNoJointHas) {
  const fs::path d = freshDir("profile_initial_joint");
  expectOneLine(d, {"robot.initial_joints_deg.l_elbw=10"},
                "key 'robot.initial_joints_deg.l_elbw': expected a joint of ");
}
