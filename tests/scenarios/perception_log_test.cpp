// perception.csv: one row per frame and keypoint, each keypoint's decision from the frame's
// report, the error of what was passed against the truth (computed here by hand), empty cells
// where a value does not exist.
#include "scenarios/perception_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace ppsbed::scenarios {
namespace {
namespace fs = std::filesystem;
namespace st = core::stereo;
using core::Keypoint;
constexpr int I(Keypoint k) { return static_cast<int>(k); }

std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(PerceptionLog, EachKeypointGetsItsDecisionAndTheErrorOfWhatWasPassed) {
  const fs::path dir = fs::path(testing::TempDir()) / "perception_log";
  fs::remove_all(dir);
  fs::create_directories(dir);
  core::Skeleton3D truth, out;
  core::Keypoints2D truth2d, kp;
  st::FrameReport report;
  for (int k = 0; k < core::kNumKeypoints; ++k) truth.points[k] = {Eigen::Vector3d(-1, 0, 0), true};
  // The head: measured and passed 3 cm off (error 0.03). The left hand: measured on the
  // background and dropped; the filter holds it. The right knee: no 2D keypoint.
  kp.points[I(Keypoint::kHead)] = {Eigen::Vector2d(100, 50), 0.9, true};
  report.measured.points[I(Keypoint::kHead)] = {Eigen::Vector3d(-1, 0, 0.03), true};
  out.points[I(Keypoint::kHead)] = {Eigen::Vector3d(-1, 0, 0.03), true};
  kp.points[I(Keypoint::kLeftHand)] = {Eigen::Vector2d(200, 150), 0.8, true};
  report.measured.points[I(Keypoint::kLeftHand)] = {Eigen::Vector3d(-3, 0, 0), true};
  report.plausibility
      .dropped[static_cast<int>(st::Implausible::kBackground)][I(Keypoint::kLeftHand)] = 1;
  report.keypoint_status[I(Keypoint::kLeftHand)] = st::KeypointStatus::kHeld;
  out.points[I(Keypoint::kLeftHand)] = {Eigen::Vector3d(-1.1, 0, 0), true};
  report.keypoint_status[I(Keypoint::kRightKnee)] = st::KeypointStatus::kLost;
  {
    PerceptionLog log((dir / "perception.csv").string());
    std::array<bool, core::kNumKeypoints> in_view;
    in_view.fill(true);
    in_view[I(Keypoint::kLeftHand)] = false;  // its fingers out of the image
    log.add({0.5, &truth, &truth2d, &kp, &report, &out, &in_view, Eigen::Vector3d(0, 0, 0)});
    log.commit();
  }
  const auto rows = readCsv(dir / "perception.csv");
  ASSERT_EQ(rows.size(), 1u + core::kNumKeypoints);
  const auto& h = rows[0];
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  for (const auto& r : rows) ASSERT_EQ(r.size(), h.size());
  const auto& head = rows[1 + I(Keypoint::kHead)];
  EXPECT_EQ(head[col("keypoint")], "head");
  EXPECT_EQ(head[col("decision")], "passed");
  EXPECT_EQ(head[col("status")], "measured");
  EXPECT_EQ(head[col("range_m")], "1.0000");
  EXPECT_NEAR(std::stod(head[col("error_m")]), 0.03, 1e-4);
  const auto& hand = rows[1 + I(Keypoint::kLeftHand)];
  EXPECT_EQ(head[col("visible")], "1");
  EXPECT_EQ(head[col("in_view")], "1");
  EXPECT_EQ(hand[col("visible")], "1");
  EXPECT_EQ(hand[col("in_view")], "0");
  EXPECT_EQ(hand[col("decision")], "background");
  EXPECT_EQ(hand[col("status")], "held");
  EXPECT_EQ(hand[col("meas_range_m")], "3.0000");
  EXPECT_NEAR(std::stod(hand[col("error_m")]), 0.1, 1e-4);
  const auto& knee = rows[1 + I(Keypoint::kRightKnee)];
  EXPECT_EQ(knee[col("decision")], "none");
  EXPECT_EQ(knee[col("status")], "lost");
  EXPECT_EQ(knee[col("meas_x")], "");
  EXPECT_EQ(knee[col("error_m")], "");
}

TEST(PerceptionLog, AUsableKeypointWithoutA3DPointIsUnmeasured) {
  st::FrameReport report;
  EXPECT_EQ(perceptionDecision(report, true, false, 0), "unmeasured");
  EXPECT_EQ(perceptionDecision(report, true, true, 0), "passed");
  EXPECT_EQ(perceptionDecision(report, false, false, 0), "none");
  report.plausibility.dropped[static_cast<int>(st::Implausible::kSelf)][0] = 1;
  EXPECT_EQ(perceptionDecision(report, true, true, 0), "self");
}

}  // namespace
}  // namespace ppsbed::scenarios
