// `ppsbed bench perception` on a small configuration: one approach over one range bin, two
// still frames at each end (a few seconds). With oracle2d without noise the 2D keypoints
// are the truth's projections, so the 2D error is nil and the 3D error is the stereo's
// alone; the frame count is the schedule's closed form; two runs give the same bytes (all
// but timing.csv); BlazePose's keypoints passed on stay within the 0.25 m.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/tools/cli_test_util.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> small(const fs::path& out, const std::string& keypoints) {
  return {"bench",          "perception",
          "--poses",        "l_hand_straight",
          "--ranges",       "0.5,0.7",
          "--still-frames", "2",
          "--tau",          "1",
          "--set",          "perception.keypoints=" + keypoints,
          "--set",          "perception.pose.oracle2d.noise_px=0",
          "--out",          out.string()};
}

// The rows of perception_by_range.csv as column → value maps.
std::vector<std::map<std::string, std::string>> rows(const fs::path& csv) {
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  std::vector<std::map<std::string, std::string>> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> r;
    std::string c;
    for (std::size_t i = 0; i < header.size() && std::getline(ls, c, ','); ++i) r[header[i]] = c;
    if (line.back() == ',') r[header.back()] = "";
    out.push_back(r);
  }
  return out;
}

const std::map<std::string, std::string>* find(
    const std::vector<std::map<std::string, std::string>>& rs, const std::string& approach,
    const std::string& kp, const std::string& lo, const std::string& hi) {
  for (const auto& r : rs)
    if (r.at("approach") == approach && r.at("keypoint") == kp && r.at("range_lo_m") == lo &&
        r.at("range_hi_m") == hi)
      return &r;
  return nullptr;
}

}  // namespace

TEST(BenchPerception, Oracle2dWithoutNoiseMeasuresTheStereoAlone) {
  const fs::path a = freshDir("bench_a"), b = freshDir("bench_b");
  const auto ra = runPpsbed(small(a, "oracle2d"));
  ASSERT_EQ(ra.code, 0) << ra.output;
  const auto rs = rows(a / "perception_by_range.csv");
  // The approaching hand over its whole span and in its one bin.
  const auto* hand = find(rs, "l_hand_straight", "l_hand", "0", "inf");
  const auto* bin = find(rs, "all", "l_hand", "0.5", "0.7");
  ASSERT_TRUE(hand && bin) << readFile(a / "perception_by_range.csv");
  // 2 + 2 still frames and ceil(τ ln(0.7 / 0.5) / 0.033 s) + 1 = 12 moving ones.
  const int frames = 4 + static_cast<int>(std::ceil(std::log(0.7 / 0.5) / 0.033)) + 1;
  EXPECT_EQ(std::stoi(hand->at("frames")), frames);
  EXPECT_LT(std::stod(hand->at("error2d_median_px")), 1e-6);  // the oracle's input is the truth
  EXPECT_LT(std::stod(hand->at("error3d_median_m")), 0.05);   // stereo at 0.5-0.7 m
  EXPECT_EQ(std::stod(hand->at("dropout")), 0.0);
  const auto summary = nlohmann::json::parse(readFile(a / "summary.json"));
  EXPECT_EQ(summary["frames"].get<int>(), frames);
  EXPECT_EQ(summary["perception"], "oracle2d");
  EXPECT_TRUE(summary["plausibility_dropped"].contains("limb_length"));
  EXPECT_TRUE(fs::exists(a / "perception_by_range.png"));
  EXPECT_TRUE(fs::exists(a / "timing.csv"));
  // The same bytes again (the wall-clock times of timing.csv aside).
  const auto rb = runPpsbed(small(b, "oracle2d"));
  ASSERT_EQ(rb.code, 0) << rb.output;
  for (const char* f :
       {"perception_by_range.csv", "frames.csv", "plausibility.csv", "summary.json", "config.yaml"})
    EXPECT_EQ(readFile(a / f), readFile(b / f)) << f;
}

TEST(BenchPerception, BlazePosesPassedKeypointsStayWithinTheBound) {
  const fs::path a = freshDir("bench_blazepose");
  std::vector<std::string> args = small(a, "blazepose");
  args.push_back("--no-plot");
  const auto r = runPpsbed(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(a / "perception_by_range.png"));
  const auto summary = nlohmann::json::parse(readFile(a / "summary.json"));
  EXPECT_GT(summary["passed_keypoints"]["passed"].get<int>(), 0);
  EXPECT_LE(summary["passed_keypoints"]["error3d_p99_m"].get<double>(), 0.25);
  // Over everything passed, the keypoints whose truth is not visible too (measured: 6 of
  // 169, 6.8 cm at most; the whole benchmark: 495, p99 over all 0.24 m).
  EXPECT_GT(summary["passed_keypoints"]["hidden_passed"].get<int>(), 0);
  EXPECT_LE(summary["passed_keypoints"]["every_passed_error3d_p99_m"].get<double>(), 0.25);
  const auto rs = rows(a / "perception_by_range.csv");
  const auto* hand = find(rs, "l_hand_straight", "l_hand", "0", "inf");
  ASSERT_NE(hand, nullptr);
  EXPECT_LE(std::stod(hand->at("error3d_median_m")), 0.05);
  EXPECT_LE(std::stod(hand->at("dropout")), 0.2);
}
