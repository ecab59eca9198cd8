// ppsbed plot on a short oracle run: every figure is a valid, non-trivial PNG; on a made-up
// run folder, the end-effector error curve is where its numbers put it; --only keeps every
// figure named.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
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
  // An oracle run writes no perception.csv, so no perception figure.
  EXPECT_FALSE(fs::exists(dir / "run" / "figures" / "perception.png"));
  // --out and --only: one figure elsewhere.
  const auto one = runPpsbed({"plot", (dir / "run").string(), "--out", (dir / "elsewhere").string(),
                              "--only", "ee_error"});
  ASSERT_EQ(one.code, 0) << one.output;
  expectNonTrivialPng(dir / "elsewhere" / "ee_error.png");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "elsewhere"), fs::directory_iterator()), 1);
  // Several names, in one group or one --only each: all of them.
  for (const auto& only : {std::vector<std::string>{"--only", "ee_error", "clearance"},
                           std::vector<std::string>{"--only", "ee_error", "--only", "clearance"}}) {
    const fs::path out = freshDir("plot_two");
    std::vector<std::string> a = {"plot", (dir / "run").string(), "--out", out.string()};
    a.insert(a.end(), only.begin(), only.end());
    const auto two = runPpsbed(a);
    ASSERT_EQ(two.code, 0) << two.output;
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(out)) files.insert(e.path().filename().string());
    EXPECT_EQ(files, (std::set<std::string>{"clearance.png", "ee_error.png"})) << only.size();
  }
  const auto bad = runPpsbed({"plot", (dir / "run").string(), "--only", "nope"});
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "unknown figure 'nope'")) << bad.output;
}

namespace {
// Columns [begin, end) of the longest run of consecutive x whose value is within 2 of y.
std::pair<int, int> longestRun(const std::vector<int>& ys, int y) {
  std::pair<int, int> best{0, 0};
  int start = -1;
  for (int x = 0; x <= static_cast<int>(ys.size()); ++x) {
    const bool in = x < static_cast<int>(ys.size()) && ys[x] >= 0 && std::abs(ys[x] - y) <= 2;
    if (in && start < 0) start = x;
    if (!in && start >= 0) {
      if (x - start > best.second - best.first) best = {start, x};
      start = -1;
    }
  }
  return best;
}
}  // namespace

// A made-up run whose end-effector error is 0.02 m, then 0.06 m, then 0.10 m for 3 s each:
// the red curve of ee_error.png has three flat steps of equal width, at heights above the
// x axis (y = 0) in the ratio 1 : 3 : 5.
TEST(Plot, TheErrorCurveIsWhereItsNumbersPutIt) {
  const fs::path dir = freshDir("plot_synthetic") / "run";
  fs::create_directories(dir);
  std::ofstream(dir / "config.yaml") << "name: synthetic\n";
  {
    std::ofstream ts(dir / "timeseries.csv");
    ts << "t,q_l_shoulder_pitch,ee_error\n";
    for (int i = 0; i <= 450; ++i) {
      const double t = 0.02 * i;
      ts << t << ",0," << (t < 3.0 - 1e-9 ? 0.02 : t < 6.0 - 1e-9 ? 0.06 : 0.10) << "\n";
    }
  }
  const auto r = runPpsbed({"plot", dir.string(), "--only", "ee_error", "--dpi", "100"});
  ASSERT_EQ(r.code, 0) << r.output;
  const cv::Mat img = cv::imread((dir / "figures" / "ee_error.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // matplotlib's tab:red (214, 39, 40), BGR here; the lowest red pixel of each column.
  std::vector<int> y_of(img.cols, -1);
  for (int x = 0; x < img.cols; ++x)
    for (int y = 0; y < img.rows; ++y) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      if (std::abs(c[2] - 214) < 15 && std::abs(c[1] - 39) < 15 && std::abs(c[0] - 40) < 15)
        y_of[x] = y;
    }
  // The three levels: the most common rows of the red columns, lowest first.
  std::map<int, int> count;
  for (int y : y_of)
    if (y >= 0) ++count[y];
  std::vector<std::pair<int, int>> by_count;
  for (const auto& [y, n] : count) by_count.push_back({n, y});
  std::sort(by_count.rbegin(), by_count.rend());
  ASSERT_GE(by_count.size(), 3u);
  std::vector<int> levels = {by_count[0].second, by_count[1].second, by_count[2].second};
  std::sort(levels.rbegin(), levels.rend());  // image rows grow downwards: 0.02 first
  const auto low = longestRun(y_of, levels[0]), mid = longestRun(y_of, levels[1]),
             high = longestRun(y_of, levels[2]);
  // In time order, each 3 s wide (to a few pixels: the line's caps and the steps' joins).
  EXPECT_LT(low.first, mid.first);
  EXPECT_LT(mid.first, high.first);
  const int w_low = low.second - low.first, w_mid = mid.second - mid.first,
            w_high = high.second - high.first;
  EXPECT_GT(w_low, 150);
  EXPECT_NEAR(w_mid, w_low, 6);
  EXPECT_NEAR(w_high, w_low, 6);
  // The x axis (the bottom spine): the darkest long row below the curve.
  int axis = -1, best = 0;
  for (int y = levels[0] + 1; y < img.rows; ++y) {
    int dark = 0;
    for (int x = low.first; x < high.second; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      dark += c[0] < 80 && c[1] < 80 && c[2] < 80;
    }
    if (dark > best) best = dark, axis = y;
  }
  ASSERT_GT(best, (high.second - low.first) * 9 / 10) << "no x axis found";
  const double h1 = axis - levels[0], h3 = axis - levels[1], h5 = axis - levels[2];
  EXPECT_NEAR(h3 / h1, 3.0, 0.25) << h1 << " " << h3 << " " << h5;
  EXPECT_NEAR(h5 / h1, 5.0, 0.4) << h1 << " " << h3 << " " << h5;
}

// A made-up camera run: the left hand passed with a 0.05 m error for 3 s, then in view but
// missed for 3 s, then partly outside the image for 3 s. perception.png shows the two bands
// (missed: #f4b6b6, partly outside: #dddddd) side by side, each a third of the time axis,
// in the left hand's panel. The right hand, hidden throughout, had a guess passed in the
// middle 3 s: its panel shows that third as the band #cfe2f3. An oracle run (no
// perception.csv) asked for it is exit 2.
TEST(Plot, ThePerceptionFigureShowsWhereTheHandWasMissed) {
  const fs::path dir = freshDir("plot_perception") / "run";
  fs::create_directories(dir);
  std::ofstream(dir / "config.yaml") << "name: synthetic\n";
  {
    std::ofstream ts(dir / "timeseries.csv");
    ts << "t,q_l_shoulder_pitch,ee_error\n";
    for (int i = 0; i <= 450; ++i) ts << 0.02 * i << ",0,0.01\n";
    std::ofstream pc(dir / "perception.csv");
    pc << "t,keypoint,visible,in_view,range_m,status,error_m,out_x,out_y,out_z,true_x,true_y,"
          "true_z\n";
    for (int i = 0; i < 270; ++i) {
      const double t = i / 30.0;
      const int phase = i / 90;  // 0 passed, 1 missed in view, 2 partly outside the image
      pc << t << ",l_hand,1," << (phase == 2 ? 0 : 1) << ",0.8,"
         << (phase == 0 ? "measured,0.05" : "lost,") << ",,,,,,\n";
      pc << t << ",head,1,1,0.5,measured,0.02,,,,,,\n";
      pc << t << ",r_hand,0,0,1.1,"
         << (phase == 1 ? "held,,-0.5,0.1,0.2,-0.5,-0.2,-0.2" : "lost,,,,,,,") << "\n";
    }
  }
  const auto r = runPpsbed({"plot", dir.string(), "--only", "perception", "--dpi", "100"});
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path png = dir / "figures" / "perception.png";
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << png;
  EXPECT_GE(img.cols, 800);
  // Along a row through the left hand's panel (the top third of the figure), the columns of
  // each band colour.
  const auto columns = [&](int y, cv::Vec3b bgr) {
    std::pair<int, int> span{img.cols, -1};
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      if (std::abs(c[0] - bgr[0]) <= 3 && std::abs(c[1] - bgr[1]) <= 3 &&
          std::abs(c[2] - bgr[2]) <= 3)
        span = {std::min(span.first, x), std::max(span.second, x)};
    }
    return span;
  };
  int row = -1;
  for (int y = img.rows / 12; y < img.rows / 3 && row < 0; ++y)
    if (columns(y, {182, 182, 244}).second > 0 && columns(y, {221, 221, 221}).second > 0) row = y;
  ASSERT_GE(row, 0) << "no row crosses both bands in the left hand's panel";
  const auto missed = columns(row, {182, 182, 244}), outside = columns(row, {221, 221, 221});
  const int w_missed = missed.second - missed.first, w_outside = outside.second - outside.first;
  EXPECT_GT(w_missed, 100);
  EXPECT_NEAR(w_outside, w_missed, 6);
  EXPECT_NEAR(outside.first, missed.second, 4);  // the second band follows the first
  // The passed third lies before both: the missed band starts about one band width in.
  EXPECT_GT(missed.first, w_missed * 3 / 4);
  // The right hand's panel (the middle third): the guessed band where the missed one is above.
  int row_r = -1;
  for (int y = img.rows / 3 + img.rows / 24; y < 2 * img.rows / 3 && row_r < 0; ++y)
    if (columns(y, {243, 226, 207}).second > 0) row_r = y;
  ASSERT_GE(row_r, 0) << "no guessed band in the right hand's panel";
  const auto guessed = columns(row_r, {243, 226, 207});
  EXPECT_NEAR(guessed.first, missed.first, 4);
  EXPECT_NEAR(guessed.second, missed.second, 4);
  // Asked for on a run without perception.csv: one line, exit 2.
  fs::remove(dir / "perception.csv");
  const auto none = runPpsbed({"plot", dir.string(), "--only", "perception"});
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_TRUE(contains(none.output, "no perception.csv")) << none.output;
}
