// ppsbed campaign on short oracle runs: every sample an ordinary run folder whose config.yaml
// alone replays it (same bytes), the catalogue's figures against the run's own timeseries,
// resume after a real SIGKILL (nothing lost, nothing redone), and bad input (exit 2).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/tools/cli_test_util.hpp"
#include "tools/batch/process.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;

namespace {
std::string writeCampaign(const fs::path& dir, int n, double duration_s) {
  const fs::path p = dir / "campaign.yaml";
  std::ofstream(p) << "name: t\nscenario: " << staticReach() << "\nseed: 3\nn: " << n
                   << "\nset: [perception.keypoints=oracle, duration_s=" << duration_s
                   << ", \"human.position=[-0.6, -0.15, 0]\"]\n"
                   << "sample:\n  human_part: {choice: [l_hand, r_hand]}\n  robot_part: l_palm\n"
                   << "  azimuth_deg: {uniform: [-40, 40]}\n  speed: {uniform: [0.2, 0.4]}\n"
                   << "  t_arrive: 1.5\n  dwell: 0.2\n  avoidance: {choice: [true, false]}\n";
  return p.string();
}

// `ppsbed campaign FILE --out OUT --jobs 1 --quiet`, its output into `log`.
bt::ProcessSpec campaignProcess(const std::string& file, const fs::path& out, const fs::path& log) {
  return {{PPSBED_EXE, "campaign", file, "--out", out.string(), "--jobs", "1", "--quiet"},
          log.string(),
          ""};
}

// Waits (30 s at most) until the catalogue counts `n` runs done.
bool waitForDone(const fs::path& db, int n) {
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (fs::exists(db) && sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status = 'done'") ==
                              std::vector<std::string>{std::to_string(n)})
      return true;
  }
  return false;
}

// Sends `signal` to the process and waits for it to end; its wait status.
int signalAndWait(pid_t pid, int signal) {
  kill(pid, signal);
  int st = 0;
  waitpid(pid, &st, 0);
  return st;
}

long long mtimeNs(const fs::path& p) {
  struct stat st {};
  stat(p.c_str(), &st);
  return st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
}
}  // namespace

TEST(Campaign, SamplesRunIntoOrdinaryFoldersThatReplay) {
  const fs::path dir = freshDir("campaign_e2e");
  const std::string file = writeCampaign(dir, 4, 2.5);
  const fs::path out = dir / "out";
  const auto r = runPpsbed({"campaign", file, "--out", out.string(), "--jobs", "2", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path db = out / "catalog.sqlite";
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status = 'done'"),
            std::vector<std::string>{"4"});
  // The catalogue's minimum clearance is the timeseries' smallest d_ column.
  for (const auto& row : sqlRows(db, "SELECT id, min_clearance_m FROM runs")) {
    const std::string id = row.substr(0, row.find('|'));
    EXPECT_NEAR(std::stod(row.substr(row.find('|') + 1)),
                minOfTimeseries(out / "runs" / id / "timeseries.csv"), 1e-6)
        << id;
  }
  // The episodes the runner wrote into summary.json are the catalogue's episode rows.
  for (const auto& row : sqlRows(db, "SELECT id, episodes FROM runs")) {
    const std::string id = row.substr(0, row.find('|'));
    const auto j = nlohmann::json::parse(readFile(out / "runs" / id / "summary.json"));
    if (!j.contains("episodes")) continue;  // a runner without episodes: NULL
    EXPECT_EQ(row.substr(row.find('|') + 1), std::to_string(j["episodes"].size())) << id;
    EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM episodes WHERE run_id = '" + id + "'"),
              std::vector<std::string>{std::to_string(j["episodes"].size())});
  }
  // config.yaml alone replays the run: the same bytes.
  const fs::path replay = dir / "replay";
  const auto rr = runPpsbed({"run", (out / "runs" / "00001" / "config.yaml").string(), "--out",
                             replay.string(), "--quiet"});
  ASSERT_EQ(rr.code, 0) << rr.output;
  for (const char* f : {"config.yaml", "timeseries.csv", "events.csv"})
    EXPECT_EQ(readFile(replay / f), readFile(out / "runs" / "00001" / f)) << f;
  // The same command again: nothing to do, nothing redone.
  const auto t = mtimeNs(out / "runs" / "00000" / "summary.json");
  const auto again = runPpsbed({"campaign", file, "--out", out.string(), "--quiet"});
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "0 to do (4 done")) << again.output;
  EXPECT_EQ(mtimeNs(out / "runs" / "00000" / "summary.json"), t);
}

TEST(Campaign, KilledCampaignLosesNothingAndRedoesNothing) {
  const fs::path dir = freshDir("campaign_kill");
  const std::string file = writeCampaign(dir, 5, 3.0);
  const fs::path out = dir / "out", db = out / "catalog.sqlite";
  const bt::ProcessSpec p = campaignProcess(file, out, dir / "log1");
  const pid_t pid = bt::spawnProcess(p);
  ASSERT_TRUE(waitForDone(db, 2)) << bt::fileTail(p.log_path, 2000);
  const int st = signalAndWait(pid, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(sqlRows(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  const auto done =
      sqlRows(db, "SELECT id, finished FROM campaign_runs WHERE status = 'done' ORDER BY id");
  std::map<std::string, long long> mtime;
  for (const auto& row : done) {
    const std::string id = row.substr(0, row.find('|'));
    mtime[id] = mtimeNs(out / "runs" / id / "summary.json");
  }
  const auto r = runPpsbed({"campaign", file, "--out", out.string(), "--jobs", "1", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status = 'done'"),
            std::vector<std::string>{"5"});
  // The runs done before the kill kept their rows and their files.
  for (const auto& row : done) {
    const std::string id = row.substr(0, row.find('|'));
    EXPECT_EQ(sqlRows(db, "SELECT id, finished FROM campaign_runs WHERE id = '" + id + "'"),
              std::vector<std::string>{row});
    EXPECT_EQ(mtimeNs(out / "runs" / id / "summary.json"), mtime[id]) << id;
  }
}

// SIGINT (not a kill): the campaign stops its running run, puts it back in the queue, says
// how to resume and fails; the same command then finishes the campaign.
TEST(Campaign, InterruptedCampaignSaysHowToResumeAndQueuesItsRuns) {
  const fs::path dir = freshDir("campaign_int");
  const std::string file = writeCampaign(dir, 4, 3.0);
  const fs::path out = dir / "out", db = out / "catalog.sqlite";
  const bt::ProcessSpec p = campaignProcess(file, out, dir / "log1");
  const pid_t pid = bt::spawnProcess(p);
  ASSERT_TRUE(waitForDone(db, 1)) << bt::fileTail(p.log_path, 2000);
  const int st = signalAndWait(pid, SIGINT);
  const std::string log = bt::fileTail(p.log_path, 2000);
  ASSERT_TRUE(WIFEXITED(st)) << "expected an exit, got a signal; " << log;
  EXPECT_NE(WEXITSTATUS(st), 0) << log;
  EXPECT_TRUE(contains(log, "interrupted; run the same command to resume")) << log;
  EXPECT_EQ(sqlRows(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status IN ('running', 'failed')"),
            std::vector<std::string>{"0"})
      << "expected the interrupted run queued again, not running or failed";
  const auto r = runPpsbed({"campaign", file, "--out", out.string(), "--jobs", "1", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(sqlRows(db, "SELECT COUNT(*) FROM runs WHERE status = 'done'"),
            std::vector<std::string>{"4"});
}

TEST(CampaignBadInput, ExitTwoWithOneLine) {
  const fs::path dir = freshDir("campaign_bad");
  const fs::path f = dir / "bad.yaml";
  std::ofstream(f) << "scenario: " << staticReach() << "\nn: 0\n";
  const auto r = runPpsbed({"campaign", f.string(), "--out", (dir / "o").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "bad.yaml: key 'n': expected at least 1 run, got 0")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "o"));  // nothing written
  // Collect on a folder that is not a campaign.
  fs::create_directories(dir / "empty");
  const auto c = runPpsbed({"campaign", "--collect", (dir / "empty").string()});
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_TRUE(contains(c.output, "not a campaign folder (no catalog.sqlite")) << c.output;
  // Slurm not running (a configuration whose controller port nobody listens on): the
  // message names the script that starts one.
  const fs::path conf = dir / "dead_slurm.conf";
  std::ofstream(conf)
      << "ClusterName=dead\nSlurmctldHost=localhost\nSlurmctldPort=9\n"
      << "NodeName=localhost CPUs=1 State=UNKNOWN\nPartitionName=p Nodes=localhost Default=YES\n";
  const fs::path ok = dir / "ok.yaml";
  std::ofstream(ok) << "scenario: " << staticReach()
                    << "\nn: 1\nset: [perception.keypoints=oracle, duration_s=0.5]\n";
  const auto s = runProgram({"/usr/bin/env", "SLURM_CONF=" + conf.string(), PPSBED_EXE, "campaign",
                             ok.string(), "--out", (dir / "s").string(), "--slurm"});
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_TRUE(contains(s.output, "tools/slurm/local-slurm start")) << s.output;
}

TEST(Campaign, MocapClipIsPlacedSoTheHandPassesThroughThePart) {
  if (!fs::exists("/usr/share/assimp/models/BVH/01_01.bvh"))
    GTEST_SKIP() << "assimp-testmodels not installed";
  const fs::path dir = freshDir("campaign_mocap");
  const fs::path file = dir / "mocap.yaml";
  std::ofstream(file)
      << "name: m\nscenario: " << staticReach() << "\nseed: 2\nn: 2\n"
      << "set: [perception.keypoints=oracle, duration_s=2.1, control.avoidance=false]\n"
      << "mocap: {folder: /usr/share/assimp/models/BVH, clips: \"01_*.bvh\"}\n"
      << "sample:\n  human_part: l_hand\n  robot_part: l_hand_ee\n  t_arrive: 2.0\n"
      << "  mocap_heading_deg: {uniform: [-20, 20]}\n";
  const fs::path out = dir / "out";
  const auto r = runPpsbed({"campaign", file.string(), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& row : sqlRows(out / "catalog.sqlite", "SELECT id, mocap_miss_m FROM runs")) {
    const std::string id = row.substr(0, row.find('|'));
    const double miss = std::stod(row.substr(row.find('|') + 1));
    // The true hand at t_arrive against the part's origin: the controller's logged hand
    // position x_n (the l_hand_ee origin, R) at t = 0, the robot's initial configuration.
    std::ifstream in(out / "runs" / id / "timeseries.csv");
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> cols;
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
    auto col = [&](const std::string& n) {
      return std::find(cols.begin(), cols.end(), n) - cols.begin();
    };
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');)
        v.push_back(c.empty() ? 0.0 : std::atof(c.c_str()));
      rows.push_back(v);
    }
    const auto& first = rows.front();
    const auto at = std::find_if(rows.begin(), rows.end(),
                                 [&](const auto& v) { return std::abs(v[0] - 2.0) < 1e-6; });
    ASSERT_NE(at, rows.end());
    const double dx = (*at)[col("true_l_hand_x")] - first[col("x_n_x")];
    const double dy = (*at)[col("true_l_hand_y")] - first[col("x_n_y")];
    const double dz = (*at)[col("true_l_hand_z")] - first[col("x_n_z")];
    EXPECT_LT(std::hypot(dx, dy), 2e-3) << id;    // horizontally on the part
    EXPECT_NEAR(std::abs(dz), miss, 2e-3) << id;  // the height left over is what is recorded
  }
}
