// ppsbed plot on a short oracle run: every figure is a valid, non-trivial PNG.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kFigures = {"distance_activation", "joint_velocities", "ee_error",
                                           "clearance", "overview"};

void expectNonTrivialPng(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string bytes = readFile(p);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_GT(bytes.size(), 20000u) << p;
  const cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << p << " does not decode";
  EXPECT_GE(img.cols, 800) << p;
  EXPECT_GE(img.rows, 300) << p;
  // Not blank: a few percent of the pixels are drawn, in many colours.
  int drawn = 0;
  std::set<int> colours;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      if (c[0] < 240 || c[1] < 240 || c[2] < 240) ++drawn;
      colours.insert((c[0] >> 3) << 10 | (c[1] >> 3) << 5 | (c[2] >> 3));
    }
  EXPECT_GT(drawn, img.rows * img.cols / 50) << p;
  EXPECT_GT(colours.size(), 50u) << p;
}
}  // namespace

TEST(Plot, EveryFigureIsAValidNonTrivialPng) {
  const fs::path dir = freshDir("plot");
  auto args =
      std::vector<std::string>{"run", staticReach(), "--quiet", "--out", (dir / "run").string()};
  const auto s = shortOracle(4.0);
  args.insert(args.end(), s.begin(), s.end());
  const auto run = runPpsbed(args);
  ASSERT_EQ(run.code, 0) << run.output;
  const auto r = runPpsbed({"plot", (dir / "run").string()});
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& f : kFigures) expectNonTrivialPng(dir / "run" / "figures" / (f + ".png"));
  // --out and --only: one figure elsewhere.
  const auto one = runPpsbed({"plot", (dir / "run").string(), "--out", (dir / "elsewhere").string(),
                              "--only", "ee_error"});
  ASSERT_EQ(one.code, 0) << one.output;
  expectNonTrivialPng(dir / "elsewhere" / "ee_error.png");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "elsewhere"), fs::directory_iterator()), 1);
  const auto bad = runPpsbed({"plot", (dir / "run").string(), "--only", "nope"});
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "unknown figure 'nope'")) << bad.output;
}
