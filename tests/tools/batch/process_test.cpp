// Child processes: exit codes, signals, the parallel limit, interruption.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "tools/batch/process.hpp"

namespace bt = ppsbed::tools::batch;
namespace fs = std::filesystem;

namespace {
bt::ProcessSpec sh(const std::string& script, const std::string& log = "") {
  return {{"/bin/sh", "-c", script}, log, ""};
}
}  // namespace

TEST(Process, ExitCodesSignalsOutputAndWorkingDirectory) {
  EXPECT_TRUE(bt::runProcess(sh("exit 0")).ok());
  const auto st = bt::runProcess(sh("exit 3"));
  EXPECT_EQ(st.code, 3);
  EXPECT_EQ(st.describe(), "exit status 3");
  const auto killed = bt::runProcess(sh("kill -9 $$"));
  EXPECT_EQ(killed.signal, 9);
  EXPECT_FALSE(killed.ok());
  const std::string log = testing::TempDir() + "/process_test.log";
  bt::ProcessSpec p = sh("pwd; echo to-stderr >&2", log);
  p.cwd = "/tmp";
  ASSERT_TRUE(bt::runProcess(p).ok());
  EXPECT_EQ(bt::fileTail(log, 1000), "/tmp\nto-stderr\n");
  EXPECT_EQ(bt::fileTail(log, 3), "rr\n");
  const auto missing = bt::runProcess({{"/nonexistent/program"}, log, ""});
  EXPECT_EQ(missing.code, 127);
  EXPECT_NE(bt::fileTail(log, 1000).find("/nonexistent/program"), std::string::npos);
  EXPECT_TRUE(fs::exists(bt::selfExecutable()));
}

TEST(Process, RunJobsKeepsTheParallelLimitAndReportsEveryJob) {
  std::vector<bt::ProcessSpec> jobs;
  for (int i = 0; i < 5; ++i) jobs.push_back(sh("sleep 0.15; exit " + std::to_string(i)));
  int running = 0, most = 0;
  std::vector<int> codes(jobs.size(), -1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto interrupted = bt::runJobs(
      jobs, 2, [&](std::size_t) { most = std::max(most, ++running); },
      [&](std::size_t i, bt::ExitStatus s) {
        --running;
        codes[i] = s.code;
      },
      nullptr, nullptr, 0.05);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(interrupted.empty());
  EXPECT_EQ(most, 2);
  EXPECT_EQ(running, 0);
  EXPECT_EQ(codes, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_GE(wall, 0.45);  // 5 jobs of 0.15 s, 2 at a time: at least 3 rounds
}

TEST(Process, StopFlagEndsRunningJobsAndStartsNoMore) {
  std::vector<bt::ProcessSpec> jobs;
  for (int i = 0; i < 4; ++i) jobs.push_back(sh("sleep 5"));
  bool stop = false;
  int started = 0, finished = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto interrupted = bt::runJobs(
      jobs, 2, [&](std::size_t) { ++started; }, [&](std::size_t, bt::ExitStatus) { ++finished; },
      [&] {
        if (started == 2) stop = true;
      },
      [&] { return stop; }, 0.05);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(started, 2);
  EXPECT_EQ(finished, 0);
  EXPECT_EQ(interrupted, (std::vector<std::size_t>{0, 1}));
  EXPECT_LT(wall, 3.0);
}
