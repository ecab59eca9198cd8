// `ppsbed render --run DIR --at T`: the robot at the joints a run measured at T, checked
// against eye cameras placed by the iCub's DH tables at the logged joints.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "tests/core/kinematics/dh_reference.hpp"
#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {
// The circle's 10-joint variant moves its torso, which carries the eyes: the view shows where
// the joints are.
std::string circle() { return std::string(PPSBED_SOURCE_DIR) + "/scenarios/circle.yaml"; }

// The left eye camera (OpenCV frame) from the iCub's DH tables — not from the URDF the
// program uses — at torso joints (pitch, roll, yaw) and circle.yaml's fixed gaze (neck pitch
// −18°, eyes tilt −8°, version −8°, vergence 5°: left pan −5.5°).
Eigen::Isometry3d leftCameraFromDh(double pitch, double roll, double yaw) {
  constexpr double d = M_PI / 180.0;
  Eigen::VectorXd q(8);
  q << pitch, roll, yaw, -18 * d, 0, 0, -8 * d, (-8 + 5.0 / 2) * d;
  const auto rows = ppsbed::test::eyeRows(true);
  const Eigen::Matrix4d T = ppsbed::test::dhFrame(rows, q, 7);
  // At q = 0 the camera looks along −x of R with image right = +y of R and down = −z of R;
  // that fixes the camera's rotation in the DH eye frame.
  const Eigen::Matrix4d T0 = ppsbed::test::dhFrame(rows, Eigen::VectorXd::Zero(8), 7);
  Eigen::Matrix3d R_RC0;
  R_RC0.col(0) = Eigen::Vector3d(0, 1, 0);
  R_RC0.col(1) = Eigen::Vector3d(0, 0, -1);
  R_RC0.col(2) = Eigen::Vector3d(-1, 0, 0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = T.block<3, 3>(0, 0) * (T0.block<3, 3>(0, 0).transpose() * R_RC0);
  X.translation() = T.block<3, 1>(0, 3);
  return X;
}

// Largest |uv − K·X_RC⁻¹·p_R| (px) over the keypoints keypoints.json has in the left image.
double worstProjection(const fs::path& keypoints_json, const Eigen::Isometry3d& X_RC) {
  const auto j = nlohmann::json::parse(readFile(keypoints_json));
  double worst = 0;
  int n = 0;
  for (const auto& [name, k] : j["keypoints"].items()) {
    if (!k["left"]["in_image"].get<bool>()) continue;
    const Eigen::Vector3d p_R(k["p_R"][0].get<double>(), k["p_R"][1].get<double>(),
                              k["p_R"][2].get<double>());
    const Eigen::Vector3d p_C = X_RC.inverse() * p_R;
    const Eigen::Vector2d uv(257.34 * p_C.x() / p_C.z() + 160, 257.34 * p_C.y() / p_C.z() + 120);
    const Eigen::Vector2d got(k["left"]["uv"][0].get<double>(), k["left"]["uv"][1].get<double>());
    worst = std::max(worst, (uv - got).norm());
    ++n;
  }
  EXPECT_GE(n, 5) << keypoints_json;
  return worst;
}

// The row of timeseries.csv at time t: column name → value.
std::map<std::string, double> rowAt(const fs::path& csv, double t) {
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  for (std::istringstream h(line); std::getline(h, line, ',');) head.push_back(line);
  while (std::getline(in, line)) {
    if (std::abs(std::stod(line.substr(0, line.find(','))) - t) > 1e-9) continue;
    std::map<std::string, double> row;
    std::istringstream cells(line);
    std::string cell;
    for (const auto& name : head) {
      std::getline(cells, cell, ',');
      if (name.rfind("q_", 0) == 0) row[name] = std::stod(cell);
    }
    return row;
  }
  return {};
}
}  // namespace

TEST(RenderRun, TheRobotStandsAtTheJointsTheRunMeasured) {
  const fs::path dir = freshDir("render_run");
  std::vector<std::string> args = {"run", circle(), "--out", (dir / "run").string(), "--quiet"};
  for (const auto& a : shortOracle(3.0)) args.push_back(a);
  args.insert(args.end(), {"--set", "control.use_torso=true"});
  const auto r = runPpsbed(args);
  ASSERT_EQ(r.code, 0) << r.output;
  auto render = [&](const std::vector<std::string>& source, const std::string& at,
                    const std::string& out) {
    std::vector<std::string> a = {"render"};
    a.insert(a.end(), source.begin(), source.end());
    for (const std::string& s :
         {std::string("--at"), at, std::string("--out"), (dir / out).string()})
      a.push_back(s);
    const auto rr = runPpsbed(a);
    ASSERT_EQ(rr.code, 0) << rr.output;
    ASSERT_TRUE(fs::exists(dir / out / "keypoints.json")) << out;
  };
  const std::vector<std::string> of_run = {"--run", (dir / "run").string()};
  const std::vector<std::string> of_scenario = {circle()};
  render(of_run, "2.5", "run_2.5");
  render(of_scenario, "2.5", "scenario_2.5");
  // The scenario's own render has the torso at its initial 0; the run's render at the torso
  // the run logged at 2.5 s. Each frame's human keypoints project where a camera placed by
  // the DH tables at those joints sees them.
  const auto row = rowAt(dir / "run" / "timeseries.csv", 2.5);
  ASSERT_EQ(row.count("q_torso_yaw"), 1u);
  const Eigen::Isometry3d at_run =
      leftCameraFromDh(row.at("q_torso_pitch"), row.at("q_torso_roll"), row.at("q_torso_yaw"));
  const Eigen::Isometry3d at_start = leftCameraFromDh(0, 0, 0);
  EXPECT_LT(worstProjection(dir / "run_2.5/keypoints.json", at_run), 1e-3);
  EXPECT_LT(worstProjection(dir / "scenario_2.5/keypoints.json", at_start), 1e-3);
  // The torso has moved the eyes enough to tell the two apart.
  EXPECT_GT(worstProjection(dir / "run_2.5/keypoints.json", at_start), 2.0);
  // And the images differ accordingly.
  const cv::Mat a = cv::imread((dir / "run_2.5/left.png").string()),
                b = cv::imread((dir / "scenario_2.5/left.png").string());
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_GT(cv::mean(diff)[0], 3.0);
}

TEST(RenderRun, BadRunFolderOrTime) {
  const fs::path dir = freshDir("render_run_bad");
  const auto missing = runPpsbed(
      {"render", "--run", (dir / "nope").string(), "--at", "1", "--out", (dir / "o").string()});
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_TRUE(contains(missing.output, "nope")) << missing.output;
  std::vector<std::string> args = {"run", circle(), "--out", (dir / "run").string(), "--quiet"};
  for (const auto& a : shortOracle(1.0)) args.push_back(a);
  ASSERT_EQ(runPpsbed(args).code, 0);
  const auto late = runPpsbed(
      {"render", "--run", (dir / "run").string(), "--at", "5", "--out", (dir / "o").string()});
  EXPECT_EQ(late.code, 2) << late.output;
  EXPECT_TRUE(contains(late.output, "--at")) << late.output;
  const auto both = runPpsbed(
      {"render", "--run", (dir / "run").string(), "--robot-only", "--out", (dir / "o").string()});
  EXPECT_EQ(both.code, 2) << both.output;
}

// A robot profile with its own cameras — both fixed in the world, looking along −x_W (at the
// person) with image right = +y_W and down = −z_W, 7 cm apart along +y_W — and intrinsics of
// its own: `ppsbed render` draws at the profile's size and its keypoints project by the
// pinhole model of those numbers from that pose; an oracle2d run (true 2D keypoints, then
// the renderer's images through SGBM and triangulation) puts the keypoints where they are,
// which it can only do if the stereo geometry has the same cameras as the rendering.
TEST(RenderRun, TheProfilesCamerasAndIntrinsicsRenderAndTriangulate) {
  const fs::path dir = freshDir("render_profile_cameras");
  // On the icub-models package, which has no eye camera links for the frames to clash with.
  const std::string urdf = writeIcubModelsPackage(dir / "pkgs");
  std::string p = readFile(std::string(PPSBED_SOURCE_DIR) + "/models/robots/icub_models.yaml");
  p = std::regex_replace(p,
                         std::regex("left: \\{link: l_eye, rpy_deg: \\[90, 0, 0\\]\\}\n  right: "
                                    "\\{link: r_eye, rpy_deg: \\[90, 0, 0\\]\\}\n  intrinsics: "
                                    "\\{[^}]*\\}"),
                         "left: {link: world, xyz: [-0.1, -0.035, 1.2], rpy_deg: [-90, 0, 90]}\n"
                         "  right: {link: world, xyz: [-0.1, 0.035, 1.2], rpy_deg: [-90, 0, 90]}\n"
                         "  intrinsics: {width: 224, height: 200, fx: 140, fy: 135, cx: 110.5, "
                         "cy: 96}");
  ASSERT_TRUE(contains(p, "fx: 140"));
  std::ofstream(dir / "cams.yaml") << p;
  const std::string scenario = std::string(PPSBED_SOURCE_DIR) + "/scenarios/static_reach.yaml";
  auto withRobot = [&](std::vector<std::string> a) {
    for (const std::string& s :
         {"robot.profile=" + (dir / "cams.yaml").string(), "robot.urdf=" + urdf,
          "robot.package_path=" + (dir / "pkgs").string()}) {
      a.push_back("--set");
      a.push_back(s);
    }
    return a;
  };
  const auto r =
      runPpsbed(withRobot({"render", scenario, "--at", "0.5", "--out", (dir / "f").string()}));
  ASSERT_EQ(r.code, 0) << r.output;
  const cv::Mat left = cv::imread((dir / "f" / "left.png").string());
  EXPECT_EQ(left.cols, 224);
  EXPECT_EQ(left.rows, 200);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = Eigen::Vector3d(0, 1, 0);
  X_WC.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  X_WC.linear().col(2) = Eigen::Vector3d(-1, 0, 0);
  X_WC.translation() = Eigen::Vector3d(-0.1, -0.035, 1.2);
  const Eigen::Isometry3d X_RW(Eigen::Translation3d(0, 0, -1.25));  // static_reach's root
  const auto j = nlohmann::json::parse(readFile(dir / "f" / "keypoints.json"));
  int n = 0;
  for (const auto& [name, k] : j["keypoints"].items()) {
    if (!k["left"]["in_image"].get<bool>()) continue;
    const Eigen::Vector3d p_R(k["p_R"][0].get<double>(), k["p_R"][1].get<double>(),
                              k["p_R"][2].get<double>());
    const Eigen::Vector3d p_C = X_WC.inverse() * (X_RW.inverse() * p_R);
    const Eigen::Vector2d uv(140 * p_C.x() / p_C.z() + 110.5, 135 * p_C.y() / p_C.z() + 96);
    EXPECT_LT(
        (uv - Eigen::Vector2d(k["left"]["uv"][0].get<double>(), k["left"]["uv"][1].get<double>()))
            .norm(),
        1e-6)
        << name;
    ++n;
  }
  EXPECT_GE(n, 5);
  const auto args = withRobot({"run", scenario, "--quiet", "--out", (dir / "run").string(), "--set",
                               "perception.keypoints=oracle2d", "--set", "duration_s=1"});
  const auto run = runPpsbed(args);
  ASSERT_EQ(run.code, 0) << run.output;
  const auto s = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  // Against the rig's anatomy (joint centres, the nose): the head and the elbows within 3 cm
  // — the rendered disparity gives the true depth only through the rendering's focal length
  // and baseline (the shoulder and hip sites sit 6–10 cm off the joint centres, as always).
  for (const char* k : {"head", "l_elbow", "r_elbow"}) {
    EXPECT_GT(s["perception_error_m"][k]["frames"].get<int>(), 15) << k;
    EXPECT_LT(s["perception_error_m"][k]["median"].get<double>(), 0.03) << k;
  }
}
