// ppsbed regress on a short oracle baseline: --update --add writes it (digests equal to
// coreutils' sha256sum), an unchanged build passes, a clearance drop beyond the tolerance,
// more contacts, and outputs that differ from the baseline (--quick) fail with the table.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/tools/cli_test_util.hpp"
#include "tools/batch/baseline.hpp"
#include "tools/batch/digest.hpp"
#include "tools/batch/process.hpp"

using namespace ppsbed::tools_test;
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;

namespace {
std::string sha256sum(const fs::path& p) {
  FILE* f = popen(("sha256sum '" + p.string() + "'").c_str(), "r");
  char buf[65] = {};
  const std::size_t n = f ? std::fread(buf, 1, 64, f) : 0;
  if (f) pclose(f);
  return n == 64 ? std::string(buf) : "";
}
nlohmann::ordered_json readJson(const fs::path& p) {
  return nlohmann::ordered_json::parse(readFile(p));
}
void writeJson(const fs::path& p, const nlohmann::ordered_json& j) {
  std::ofstream(p) << j.dump(2);
}
}  // namespace

TEST(Regress, BaselineMadeThenCheckedAgainstDropsContactsAndDigests) {
  const fs::path dir = freshDir("regress");
  const fs::path base = dir / "baselines";
  const auto add =
      runPpsbed({"regress", "--baselines", base.string(), "--update", "--add", staticReach(),
                 "--name", "tiny", "--set", "perception.keypoints=oracle", "--set", "duration_s=2",
                 "--seed", "3", "--keep", (dir / "keep0").string()});
  ASSERT_EQ(add.code, 0) << add.output;
  const fs::path file = base / "tiny.json";
  ASSERT_TRUE(fs::exists(file));
  const auto j = readJson(file);
  EXPECT_EQ(j["name"], "tiny");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_FALSE(fs::path(j["scenario"].get<std::string>()).is_absolute());
  EXPECT_EQ(fs::canonical(base / j["scenario"].get<std::string>()), fs::canonical(staticReach()));
  EXPECT_EQ(j["overrides"], (nlohmann::json{"perception.keypoints=oracle", "duration_s=2"}));
  // The digests of the byte-deterministic files are those of sha256sum.
  const fs::path run = dir / "keep0" / "00_tiny" / "a";
  for (const char* f : {"config.yaml", "timeseries.csv", "events.csv"})
    EXPECT_EQ(j["sha256"][f], sha256sum(run / f)) << f;
  EXPECT_EQ(j["min_clearance_m"], readJson(run / "summary.json")["min_clearance_m"]);

  // Unchanged: passes, the two runs are identical.
  const auto ok = runPpsbed({"regress", "--baselines", base.string()});
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "ok (2 runs identical)")) << ok.output;
  EXPECT_TRUE(contains(ok.output, "baseline value")) << ok.output;

  // The committed minimum was 5 cm larger: now it "dropped".
  std::string pair;
  double m = 1e9;
  for (const auto& [k, v] : j["min_clearance_m"].items())
    if (v.get<double>() < m) {
      m = v.get<double>();
      pair = k;
    }
  auto raised = j;
  raised["min_clearance_m"][pair] = m + 0.05;
  writeJson(file, raised);
  const auto drop = runPpsbed({"regress", "--baselines", base.string(), "--quick"});
  EXPECT_EQ(drop.code, 1) << drop.output;
  EXPECT_TRUE(contains(drop.output, "FAIL (dropped")) << drop.output;
  EXPECT_TRUE(contains(drop.output, pair)) << drop.output;
  const auto tolerant =
      runPpsbed({"regress", "--baselines", base.string(), "--quick", "--tolerance", "0.06"});
  EXPECT_EQ(tolerant.code, 0) << tolerant.output;

  // Fewer contacts in the baseline than now.
  auto contacts = j;
  contacts["contacts"] = -1;
  writeJson(file, contacts);
  const auto more = runPpsbed({"regress", "--baselines", base.string(), "--quick"});
  EXPECT_EQ(more.code, 1) << more.output;
  EXPECT_TRUE(contains(more.output, "FAIL (more contacts)")) << more.output;

  // Outputs that differ from the baseline: --quick fails, the full check reports "changed".
  auto digest = j;
  digest["sha256"]["timeseries.csv"] = std::string(64, '0');
  writeJson(file, digest);
  const auto quick = runPpsbed({"regress", "--baselines", base.string(), "--quick"});
  EXPECT_EQ(quick.code, 1) << quick.output;
  EXPECT_TRUE(contains(quick.output, "differs from the baseline")) << quick.output;
  const auto full = runPpsbed({"regress", "--baselines", base.string()});
  EXPECT_EQ(full.code, 0) << full.output;
  EXPECT_TRUE(contains(full.output, "changed")) << full.output;

  // --update refreshes the file from a new run.
  const auto upd = runPpsbed({"regress", "--baselines", base.string(), "--update"});
  EXPECT_EQ(upd.code, 0) << upd.output;
  EXPECT_EQ(readJson(file)["sha256"], j["sha256"]);
}

TEST(Regress, TwoRunsThatDifferAreNotDeterministicButWallClockFieldsDoNotCount) {
  const fs::path dir = freshDir("regress_det");
  auto args =
      std::vector<std::string>{"run", staticReach(), "--quiet", "--out", (dir / "a").string()};
  const auto s = shortOracle(0.5);
  args.insert(args.end(), s.begin(), s.end());
  ASSERT_EQ(runPpsbed(args).code, 0);
  fs::copy(dir / "a", dir / "b");
  bt::Baseline b;
  b.name = "det";
  const auto doc = bt::makeBaseline("det", "x.yaml", {}, -1, (dir / "a").string());
  b.min_clearance_m = doc["min_clearance_m"];
  b.contacts = doc["contacts"];
  b.sha256 = doc["sha256"].get<std::map<std::string, std::string>>();
  auto failures = [&] {
    int n = 0;
    for (const auto& r : bt::compareWithBaseline(b, (dir / "a").string(), (dir / "b").string(), {}))
      n += r.failed && contains(r.verdict, "not deterministic");
    return n;
  };
  EXPECT_EQ(failures(), 0);
  // Only the wall-clock figures of summary.json differ: still deterministic.
  auto summary = readJson(dir / "b" / "summary.json");
  summary["real_time_factor"] = 123.0;
  summary["timing"] = {{"wall_time_s", 99.0}};
  writeJson(dir / "b" / "summary.json", summary);
  fs::remove(dir / "b" / "timing.csv");
  EXPECT_EQ(failures(), 0);
  // One byte of the timeseries differs.
  std::string ts = readFile(dir / "b" / "timeseries.csv");
  ts[ts.size() / 2] = ts[ts.size() / 2] == '1' ? '2' : '1';
  std::ofstream(dir / "b" / "timeseries.csv", std::ios::binary) << ts;
  EXPECT_EQ(failures(), 1);
  // A deterministic field of the summary differs.
  summary["events"] = summary["events"].get<int>() + 1;
  writeJson(dir / "b" / "summary.json", summary);
  EXPECT_EQ(failures(), 2);
}

// SIGINT while the runs go (the committed BlazePose baselines, one run at a time: each takes
// seconds): regress stops the run it was making (SIGTERM, which the run answers with an
// "interrupted" summary), says where the runs are kept, and exits with 128 + SIGINT.
TEST(Regress, InterruptedRegressStopsItsRunAndExits130) {
  const fs::path dir = freshDir("regress_int");
  const fs::path keep = dir / "runs";
  const fs::path first = keep / "00_circle_blazepose";
  bt::ProcessSpec p{{PPSBED_EXE, "regress", "--baselines",
                     std::string(PPSBED_SOURCE_DIR) + "/results/baselines/blazepose", "--keep",
                     keep.string(), "-j", "1"},
                    (dir / "log").string(),
                    ""};
  const pid_t pid = bt::spawnProcess(p);
  bool running = false;  // the first run's log exists once its process has started
  for (int i = 0; i < 600 && !running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    running = fs::exists(first / "a.log");
  }
  ASSERT_TRUE(running) << bt::fileTail(p.log_path, 2000);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::string log = bt::fileTail(p.log_path, 4000);
  ASSERT_TRUE(WIFEXITED(st)) << "expected an exit, got a signal; " << log;
  EXPECT_EQ(WEXITSTATUS(st), 128 + SIGINT) << log;
  EXPECT_TRUE(contains(log, "regress: interrupted by SIGINT; runs kept in " + keep.string()))
      << log;
  const auto summary = readJson(first / "a" / "summary.json");
  EXPECT_EQ(summary["status"], "interrupted") << summary.dump();
  EXPECT_EQ(summary["signal"], "SIGTERM") << summary.dump();
}
