// `ppsbed render --run DIR --at T`: the robot at the joints a run measured at T.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {
// The circle moves its torso, which carries the eyes: the view shows where the joints are.
std::string circle() { return std::string(PPSBED_SOURCE_DIR) + "/scenarios/circle.yaml"; }

double meanAbsDifference(const fs::path& a, const fs::path& b) {
  const cv::Mat ia = cv::imread(a.string()), ib = cv::imread(b.string());
  if (ia.empty() || ib.empty() || ia.size() != ib.size()) return -1.0;
  cv::Mat d;
  cv::absdiff(ia, ib, d);
  return cv::mean(d)[0];
}
}  // namespace

TEST(RenderRun, TheRobotStandsAtTheJointsTheRunMeasured) {
  const fs::path dir = freshDir("render_run");
  std::vector<std::string> args = {"run", circle(), "--out", (dir / "run").string(), "--quiet"};
  for (const auto& a : shortOracle(3.0)) args.push_back(a);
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
    EXPECT_EQ(rr.code, 0) << rr.output;
  };
  const std::vector<std::string> of_run = {"--run", (dir / "run").string()};
  const std::vector<std::string> of_scenario = {circle()};
  render(of_run, "0", "run_0");
  render(of_scenario, "0", "scenario_0");
  render(of_run, "2.5", "run_2.5");
  render(of_scenario, "2.5", "scenario_2.5");
  // At t = 0 the run's joints are the scenario's initial ones (up to the CSV's digits) ...
  const double at_start = meanAbsDifference(dir / "run_0/left.png", dir / "scenario_0/left.png");
  EXPECT_GE(at_start, 0.0);
  EXPECT_LT(at_start, 0.5);
  // ... by 2.5 s the torso has turned the eyes: the same human, seen from elsewhere.
  const double later = meanAbsDifference(dir / "run_2.5/left.png", dir / "scenario_2.5/left.png");
  EXPECT_GT(later, 3.0);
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
