// ppsbed batch on short oracle runs: every combination in its folder and in the catalogue,
// resume after SIGKILL and SIGINT, finished runs not redone.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/tools/cli_test_util.hpp"
#include "tools/batch/process.hpp"
#include "tools/batch/sweep.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;

namespace {
std::string writeSweep(const fs::path& dir, double duration_s, const std::string& heads,
                       const std::string& seeds) {
  const fs::path p = dir / "sweep.yaml";
  std::ofstream(p)
      << "name: t\nscenario: " << staticReach()
      << "\nset: [perception.keypoints=oracle, perception.oracle.noise_m=0.01, duration_s="
      << duration_s << "]\nparameters: {perception.valence.head: " << heads << "}\nseeds: " << seeds
      << "\n";
  return p.string();
}

void exec(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open(db.c_str(), &h);
  sqlite3_exec(h, sql.c_str(), nullptr, nullptr, nullptr);
  sqlite3_close(h);
}

// Waits until the catalogue shows a running run (or the process ended / 60 s passed).
bool waitForRunning(const fs::path& db, pid_t pid) {
  for (int i = 0; i < 600; ++i) {
    if (fs::exists(db) && !sqlRows(db, "SELECT id FROM runs WHERE status='running'").empty())
      return true;
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}
}  // namespace

TEST(Batch, EveryCombinationRunsIntoItsFolderAndTheCatalogue) {
  const fs::path dir = freshDir("batch_all");
  const std::string sweep = writeSweep(dir, 0.6, "[0.0, 1.0]", "[1, 2]");
  const fs::path out = dir / "out";
  const auto r = runPpsbed({"batch", sweep, "--jobs", "2", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "4/4")) << r.output;  // the progress line
  EXPECT_TRUE(contains(r.output, "ETA")) << r.output;
  const fs::path db = out / "catalog.sqlite";
  const auto all = sqlRows(
      db,
      "SELECT id, status, seed, json_extract(parameters, '$.\"perception.valence.head\"'), "
      "min_clearance_m, min_clearance_pairs, contacts, ee_error_median_m, real_time_factor, "
      "started, finished FROM runs ORDER BY idx");
  ASSERT_EQ(all.size(), 4u);
  const auto runs = bt::expandSweep(bt::loadSweep(sweep));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> c;
    std::stringstream ss(all[i]);
    for (std::string x; std::getline(ss, x, '|');) c.push_back(x);
    ASSERT_GE(c.size(), 11u) << all[i];
    EXPECT_EQ(c[0], runs[i].id);
    EXPECT_EQ(c[1], "done");
    EXPECT_EQ(c[2], std::to_string(runs[i].seed));
    const fs::path run_dir = out / "runs" / runs[i].id;
    ASSERT_TRUE(fs::exists(run_dir / "summary.json")) << run_dir;
    // The run really got its parameters.
    const YAML::Node cfg = YAML::LoadFile((run_dir / "config.yaml").string());
    EXPECT_DOUBLE_EQ(cfg["perception"]["valence"]["head"].as<double>(), std::stod(c[3]));
    EXPECT_EQ(cfg["seed"].as<long>(), runs[i].seed);
    EXPECT_DOUBLE_EQ(cfg["duration_s"].as<double>(), 0.6);
    // The catalogue's minimum clearance is the minimum over the run's timeseries.
    EXPECT_NEAR(std::stod(c[4]), minOfTimeseries(run_dir / "timeseries.csv"), 1e-6) << runs[i].id;
    EXPECT_GT(nlohmann::json::parse(c[5]).size(), 10u);
    EXPECT_NE(c[6], "NULL");
    EXPECT_NE(c[7], "NULL");
    EXPECT_GT(std::stod(c[8]), 0.0);
    EXPECT_LE(c[9], c[10]);  // started ≤ finished (ISO times sort as text)
  }
  // Seeds differ (oracle noise): the two seeds of one valence are different runs.
  EXPECT_NE(readFile(out / "runs" / runs[0].id / "timeseries.csv"),
            readFile(out / "runs" / runs[1].id / "timeseries.csv"));

  // Resume: a run left "running" (as by a kill) is redone, finished ones are not.
  const auto kept_time = fs::last_write_time(out / "runs" / runs[0].id / "summary.json");
  exec(db, "UPDATE runs SET status='running' WHERE id='" + runs[1].id + "'");
  const auto before = fs::last_write_time(out / "runs" / runs[1].id / "summary.json");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto again = runPpsbed({"batch", sweep, "--jobs", "2", "--out", out.string()});
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "1 to do")) << again.output;
  EXPECT_TRUE(contains(again.output, "1 interrupted redone")) << again.output;
  EXPECT_EQ(fs::last_write_time(out / "runs" / runs[0].id / "summary.json"), kept_time);
  EXPECT_GT(fs::last_write_time(out / "runs" / runs[1].id / "summary.json"), before);
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status='done'"),
            std::vector<std::string>{"4"});
  const auto third = runPpsbed({"batch", sweep, "--out", out.string()});
  EXPECT_EQ(third.code, 0) << third.output;
  EXPECT_TRUE(contains(third.output, "0 to do")) << third.output;

  // A different sweep into the same folder is refused without --force.
  const fs::path other = dir / "other";
  fs::create_directories(other);
  const std::string sweep2 = writeSweep(other, 0.6, "[0.5]", "[1]");
  const auto diff = runPpsbed({"batch", sweep2, "--out", out.string()});
  EXPECT_EQ(diff.code, 2) << diff.output;
  EXPECT_TRUE(contains(diff.output, "different sweep")) << diff.output;
}

TEST(Batch, KilledBatchResumesAndRedoesOnlyTheInterruptedRun) {
  const fs::path dir = freshDir("batch_kill");
  const std::string sweep = writeSweep(dir, 16.0, "[0.0, 1.0]", "[1]");
  const fs::path out = dir / "out";
  const fs::path db = out / "catalog.sqlite";
  bt::ProcessSpec p{{PPSBED_EXE, "batch", sweep, "--jobs", "1", "--out", out.string()},
                    (dir / "log1").string(),
                    ""};
  const pid_t pid = bt::spawnProcess(p);
  ASSERT_TRUE(waitForRunning(db, pid)) << bt::fileTail(p.log_path, 2000);
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(sqlRows(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  const auto running = sqlRows(db, "SELECT id FROM runs WHERE status='running'");
  ASSERT_EQ(running.size(), 1u);
  // The child died with the batch: no orphan finishes the interrupted run later (a 16 s
  // oracle run takes about a second).
  const fs::path summary = out / "runs" / running[0] / "summary.json";
  const bool finished_at_kill = fs::exists(summary);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  if (!finished_at_kill) {
    EXPECT_FALSE(fs::exists(summary));
  }
  const auto r = runPpsbed({"batch", sweep, "--jobs", "1", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "1 interrupted redone")) << r.output;
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status='done'"),
            std::vector<std::string>{"2"});
  EXPECT_TRUE(fs::exists(out / "runs" / running[0] / "summary.json"));
}

TEST(Batch, InterruptedBatchPutsItsRunsBackInTheQueue) {
  const fs::path dir = freshDir("batch_int");
  const std::string sweep = writeSweep(dir, 16.0, "[0.0, 1.0]", "[1]");
  const fs::path out = dir / "out";
  const fs::path db = out / "catalog.sqlite";
  bt::ProcessSpec p{{PPSBED_EXE, "batch", sweep, "--jobs", "2", "--out", out.string()},
                    (dir / "log1").string(),
                    ""};
  const pid_t pid = bt::spawnProcess(p);
  ASSERT_TRUE(waitForRunning(db, pid)) << bt::fileTail(p.log_path, 2000);
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130) << bt::fileTail(p.log_path, 2000);
  EXPECT_TRUE(contains(bt::fileTail(p.log_path, 2000), "resume"));
  EXPECT_TRUE(sqlRows(db, "SELECT id FROM runs WHERE status IN ('running', 'failed')").empty());
  EXPECT_EQ(sqlRows(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
}
