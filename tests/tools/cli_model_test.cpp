// `ppsbed model` and `ppsbed run` on robot descriptions as users have them: the repository's
// iCub rewritten with package:// mesh URIs in a package of its own (package.xml), found
// through --package-path, $PPSBED_PACKAGE_PATH, $ROS_PACKAGE_PATH or robot.package_path; and
// the bad input of issue 18 (a package not on the path, a mesh assimp cannot read, a profile
// that does not fit): exit status 2 with the names.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {

const fs::path kIcub = fs::path(PPSBED_SOURCE_DIR) / "models" / "icub";

// <dir>/pkgs/icub_meshes (package.xml + meshes/) and <dir>/robot/icub.urdf whose meshes are
// package://icub_meshes/meshes/... ; returns the URDF.
fs::path packagedIcub(const fs::path& dir) {
  const fs::path pkg = dir / "pkgs" / "icub_meshes";
  fs::create_directories(pkg);
  fs::copy(kIcub / "meshes", pkg / "meshes", fs::copy_options::recursive);
  std::ofstream(pkg / "package.xml")
      << "<package format=\"2\"><name>icub_meshes</name></package>\n";
  const std::string urdf = readFile(kIcub / "icub_upper_body.urdf");
  const std::string packaged = std::regex_replace(urdf, std::regex("filename=\"meshes/"),
                                                  "filename=\"package://icub_meshes/meshes/");
  EXPECT_NE(packaged, urdf);
  fs::create_directories(dir / "robot");
  std::ofstream(dir / "robot" / "icub.urdf") << packaged;
  return dir / "robot" / "icub.urdf";
}

}  // namespace

TEST(ModelCli, PackageUrisResolveThroughEachKindOfPath) {
  const fs::path dir = freshDir("model_pkg");
  const std::string urdf = packagedIcub(dir).string();
  const std::string pkgs = (dir / "pkgs").string();
  const auto flag = runPpsbed({"model", "check", urdf, "--package-path", pkgs});
  EXPECT_EQ(flag.code, 0) << flag.output;
  EXPECT_TRUE(contains(flag.output, ": ok (")) << flag.output;
  for (const char* var : {"PPSBED_PACKAGE_PATH", "ROS_PACKAGE_PATH"}) {
    const auto env = runProgram(
        {"/usr/bin/env", std::string(var) + "=" + pkgs, PPSBED_EXE, "model", "info", urdf});
    EXPECT_EQ(env.code, 0) << var << ": " << env.output;
    EXPECT_TRUE(contains(env.output, "l_shoulder_pitch")) << env.output;
  }
}

TEST(ModelCliBadInput, APackageNotOnThePathNamesThePackageAndTheFolders) {
  const fs::path dir = freshDir("model_nopkg");
  const std::string urdf = packagedIcub(dir).string();
  const auto r = runProgram({"/usr/bin/env", "-u", "ROS_PACKAGE_PATH", "-u", "AMENT_PREFIX_PATH",
                             "PPSBED_PACKAGE_PATH=/nonexistent/elsewhere", PPSBED_EXE, "model",
                             "check", urdf, "--package-path", (dir / "robot").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "package 'icub_meshes'")) << r.output;
  EXPECT_TRUE(contains(r.output, (dir / "robot").string() + "' (--package-path)")) << r.output;
  EXPECT_TRUE(contains(r.output, "'/nonexistent/elsewhere' (PPSBED_PACKAGE_PATH)")) << r.output;
  EXPECT_TRUE(contains(r.output, "link 'torso_1'")) << r.output;
  // A run says the same through robot.package_path.
  const fs::path out = dir / "out";
  const auto run =
      runProgram({"/usr/bin/env", "-u", "ROS_PACKAGE_PATH", "-u", "PPSBED_PACKAGE_PATH", PPSBED_EXE,
                  "run", staticReach(), "--set", "robot.urdf=" + urdf, "--set",
                  "robot.package_path=/nonexistent/a:/nonexistent/b", "--set",
                  "perception.keypoints=oracle", "--out", out.string()});
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "package 'icub_meshes'")) << run.output;
  EXPECT_TRUE(contains(run.output, "'/nonexistent/b' (robot.package_path)")) << run.output;
  // The run stops at set-up: no logs, a summary that says so (the runner's failed status).
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(contains(readFile(out / "summary.json"), "\"status\": \"failed\""));
}

TEST(ModelCliBadInput, AMeshAssimpCannotReadIsExitTwoNamingLinkAndFile) {
  const fs::path dir = freshDir("model_badmesh");
  const std::string urdf = packagedIcub(dir).string();
  std::ofstream(dir / "pkgs" / "icub_meshes" / "meshes" / "chest.obj", std::ios::trunc)
      << "this is not a mesh\n";
  const auto r = runPpsbed({"model", "check", urdf, "--package-path", (dir / "pkgs").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "link 'chest'")) << r.output;
  EXPECT_TRUE(contains(r.output, "chest.obj")) << r.output;
  const fs::path dae = dir / "pkgs" / "icub_meshes" / "meshes" / "head.obj";
  std::ofstream(dae, std::ios::trunc) << "v 0 0 0\nv 1 0 nan\nf 1 2 3\n";
  const auto n = runPpsbed({"model", "check", urdf, "--package-path", (dir / "pkgs").string()});
  EXPECT_EQ(n.code, 2) << n.output;
}

TEST(ModelCli, TheIcubProfileFitsTheIcub) {
  const auto r =
      runPpsbed({"model", "check", (kIcub / "icub_upper_body.urdf").string(), "--profile", "icub"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "fits the robot profile 'icub'")) << r.output;
}

TEST(ModelCliBadInput, AProfileThatDoesNotFitListsEveryProblemByName) {
  const fs::path dir = freshDir("model_profile");
  std::string profile = readFile(fs::path(PPSBED_SOURCE_DIR) / "models" / "robots" / "icub.yaml");
  profile = std::regex_replace(profile, std::regex("link: l_hand_ee"), "link: l_hand_eee");
  profile = std::regex_replace(profile, std::regex("eyes_tilt: eyes_tilt"), "eyes_tilt: eye_tilt");
  profile = std::regex_replace(profile, std::regex("urdf: \\.\\./icub/"), "urdf: ");
  std::ofstream(dir / "mine.yaml") << profile;
  const auto r = runPpsbed({"model", "check", (kIcub / "icub_upper_body.urdf").string(),
                            "--profile", (dir / "mine.yaml").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "arms.left.end_effector.link")) << r.output;
  EXPECT_TRUE(contains(r.output, "no link 'l_hand_eee' (did you mean 'l_hand_ee'?)")) << r.output;
  EXPECT_TRUE(contains(r.output, "no joint 'eye_tilt' (did you mean 'eyes_tilt'?)")) << r.output;
  EXPECT_TRUE(contains(r.output, "2 problem(s)")) << r.output;
  const auto u =
      runPpsbed({"model", "check", (kIcub / "icub_upper_body.urdf").string(), "--profile", "icbu"});
  EXPECT_EQ(u.code, 2) << u.output;
  EXPECT_TRUE(contains(u.output, "did you mean 'icub'")) << u.output;
}

// The repository's iCub in the icub-models naming, as tools/gen_icub_models_naming.py writes
// it (a ROS package "iCub" with package:// meshes): the icub_models profile fits it, the
// iCub profile names what it lacks.
TEST(ModelCli, TheIcubModelsProfileFitsTheIcubModelsNaming) {
  const fs::path dir = freshDir("model_icub_models");
  const std::string urdf = writeIcubModelsPackage(dir);
  EXPECT_TRUE(contains(readFile(urdf), "package://iCub/meshes/chest.obj"));
  const auto ok = runPpsbed(
      {"model", "check", urdf, "--package-path", dir.string(), "--profile", "icub_models"});
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "fits the robot profile 'icub_models'")) << ok.output;
  const auto bad =
      runPpsbed({"model", "check", urdf, "--package-path", dir.string(), "--profile", "icub"});
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(
      contains(bad.output, "arms.left.end_effector.link': the URDF has no link 'l_hand_ee'"))
      << bad.output;
  EXPECT_TRUE(contains(bad.output, "cameras.right.link': the URDF has no link 'r_eye_camera'"))
      << bad.output;
}

// static_reach with oracle perception from the icub-models package (robot.profile,
// robot.package_path) against the same run on the repository's URDF: the same robot under
// other names must give the same true clearances (1 mm: the renamed model's frames are
// appended in another order, which may reorder floating-point sums in the physics).
TEST(ModelCli, StaticReachFromTheIcubModelsNamingGivesTheSameClearances) {
  const fs::path dir = freshDir("run_icub_models");
  const std::string urdf = writeIcubModelsPackage(dir / "pkgs");
  auto args = [&](const std::string& out) {
    std::vector<std::string> a{"run", staticReach(), "--quiet", "--out", (dir / out).string()};
    const auto s = shortOracle(8.0);
    a.insert(a.end(), s.begin(), s.end());
    return a;
  };
  const auto ref = runPpsbed(args("ref"));
  ASSERT_EQ(ref.code, 0) << ref.output;
  auto a = args("renamed");
  for (const std::string& o : {"robot.urdf=" + urdf, std::string("robot.profile=icub_models"),
                               "robot.package_path=" + (dir / "pkgs").string()}) {
    a.push_back("--set");
    a.push_back(o);
  }
  const auto ren = runPpsbed(a);
  ASSERT_EQ(ren.code, 0) << ren.output;
  const auto r = nlohmann::json::parse(readFile(dir / "ref" / "summary.json"));
  const auto n = nlohmann::json::parse(readFile(dir / "renamed" / "summary.json"));
  ASSERT_FALSE(r["min_clearance_m"].empty());
  EXPECT_EQ(r["min_clearance_m"].size(), n["min_clearance_m"].size());
  for (const auto& [pair, d] : r["min_clearance_m"].items()) {
    ASSERT_TRUE(n["min_clearance_m"].contains(pair)) << pair;
    EXPECT_NEAR(n["min_clearance_m"][pair].get<double>(), d.get<double>(), 1e-3) << pair;
  }
}
