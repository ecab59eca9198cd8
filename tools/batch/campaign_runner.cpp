#include "tools/batch/campaign_runner.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/input/input_error.hpp"
#include "scenarios/stop_request.hpp"
#include "tools/batch/process.hpp"
#include "tools/batch/progress.hpp"

namespace ppsbed::tools::batch {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
bool folderIsEmpty(const fs::path& p) {
  return fs::is_directory(p) && fs::directory_iterator(p) == fs::directory_iterator();
}

std::string lastLine(std::string t) {
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// A program on $PATH (empty if none).
std::string onPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(ss, d, ':');)
    if (!d.empty() && access((fs::path(d) / name).c_str(), X_OK) == 0)
      return (fs::path(d) / name).string();
  return "";
}

void writeAtomically(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".partial";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

// How a run ended, for the catalogue.
void record(CampaignCatalog& cat, const std::string& id, const fs::path& dir, const ExitStatus& st,
            double wall, bool quiet) {
  const fs::path log = dir / "logs" / (id + ".log");
  if (st.ok()) {
    try {
      cat.markDone(id, utcNow(), wall, readOutcome((dir / "runs" / id).string()));
      return;
    } catch (const std::runtime_error& e) {
      cat.markFailed(id, utcNow(), wall, 0, e.what());
    }
  } else {
    const std::string tail = fileTail(log.string(), 4000);
    cat.markFailed(id, utcNow(), wall, st.code, st.describe() + (tail.empty() ? "" : "\n" + tail));
  }
  if (!quiet)
    std::cerr << fmt::format("run {} failed ({}): {}\n", id, st.describe(),
                             lastLine(fileTail(log.string(), 2000)));
}
}  // namespace

std::vector<std::string> runArgv(const std::string& self, const std::string& scenario,
                                 const std::vector<std::string>& overrides,
                                 const std::string& out_dir) {
  std::vector<std::string> argv = {self, "run", scenario};
  for (const auto& o : overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  argv.insert(argv.end(), {"--out", out_dir, "--quiet", "--force"});
  return argv;
}

Prepared prepare(const std::string& file, const std::string& dir, bool force, bool retry_failed,
                 long n_override) {
  Prepared p;
  p.campaign = loadCampaign(file);
  if (n_override != -1 && n_override <= 0)
    throw core::InputError(fmt::format("campaign: --n must be at least 1, got {}", n_override));
  if (n_override > 0) p.campaign.n = n_override;
  p.samples = expandCampaign(p.campaign);
  validateCampaign(p.campaign, p.samples);
  p.dir = dir;
  const fs::path out(dir), cat = out / "catalog.sqlite";
  const std::string plan = campaignPlan(p.campaign, p.samples);
  bool fresh = true;
  if (fs::exists(out) && !fs::is_directory(out))
    throw core::InputError(dir + ": exists and is not a folder");
  if (fs::exists(cat)) {
    p.catalog = std::make_unique<CampaignCatalog>(cat.string(), parameterColumns(p.campaign));
    if (p.catalog->meta("plan") == plan)
      fresh = false;
    else if (!force)
      throw core::InputError(dir + ": holds the catalogue of a different campaign (" +
                             p.catalog->meta("campaign").value_or("?") +
                             "); use another --out, or --force to start a new one there");
    else
      p.catalog->reset();
  } else if (fs::exists(out) && !folderIsEmpty(out) && !force) {
    throw core::InputError(
        dir + ": output folder exists (use --force to start a campaign in it, or another --out)");
  }
  fs::create_directories(out / "runs");
  fs::create_directories(out / "logs");
  if (!p.catalog)
    p.catalog = std::make_unique<CampaignCatalog>(cat.string(), parameterColumns(p.campaign));
  if (fresh) {
    p.catalog->setMeta("plan", plan);
    p.catalog->setMeta("campaign", fs::absolute(file).lexically_normal().string());
    p.catalog->setMeta("name", p.campaign.name);
    p.catalog->setMeta("scenario", p.campaign.scenario);
    p.catalog->setMeta("created", utcNow());
    p.catalog->setMeta("ppsbed_version", PPSBED_VERSION);
  }
  for (const auto& s : p.samples) p.catalog->addSample(s, (out / "runs" / s.id).string());
  p.requeued = p.catalog->requeueRunning();
  p.retried = retry_failed ? p.catalog->requeueFailed() : 0;
  return p;
}

namespace {

// The closing line of a local campaign: its counts and its own CPU time (this process:
// sampling, checks, catalogue, not its runs'); a failed run makes it an error.
void reportLocal(Prepared& p, std::size_t runs_this_time) {
  auto counts = p.catalog->counts();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpu = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                     1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  std::cout << fmt::format(
      "campaign {}: {} done, {} failed of {}; catalogue {}; campaign CPU {:.2f} s ({:.1f} ms per "
      "run)\n",
      p.campaign.name, counts[RunStatus::kDone], counts[RunStatus::kFailed], p.samples.size(),
      (fs::path(p.dir) / "catalog.sqlite").string(), cpu,
      1e3 * cpu / std::max<std::size_t>(1, runs_this_time));
  if (counts[RunStatus::kFailed] > 0)
    throw std::runtime_error(fmt::format("campaign {}: {} run(s) failed (see runs.error)",
                                         p.campaign.name, counts[RunStatus::kFailed]));
}

}  // namespace

void runLocal(Prepared& p, int jobs, bool quiet) {
  CampaignCatalog& cat = *p.catalog;
  const fs::path out(p.dir);
  const std::string self = selfExecutable();
  std::vector<PendingRun> todo = cat.pending();
  std::vector<ProcessSpec> specs;
  for (const auto& r : todo)
    specs.push_back({runArgv(self, p.campaign.scenario, r.overrides, r.out_dir),
                     (out / "logs" / (r.id + ".log")).string(), ""});
  auto counts = cat.counts();
  std::cerr << fmt::format(
      "campaign {}: {} run(s), {} to do ({} done, {} failed before{}{}), {} at a time → {}\n",
      p.campaign.name, p.samples.size(), todo.size(), counts[RunStatus::kDone],
      counts[RunStatus::kFailed],
      p.requeued ? fmt::format(", {} interrupted redone", p.requeued) : "",
      p.retried ? fmt::format(", {} failed retried", p.retried) : "", jobs, p.dir);
  Progress prog;
  prog.total = static_cast<int>(p.samples.size());
  prog.done = counts[RunStatus::kDone];
  prog.failed = counts[RunStatus::kFailed];
  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = Clock::now();
  int last = -1;
  auto show = [&] {
    if (quiet) return;
    prog.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (tty)
      std::cerr << "\r" << formatProgress(prog) << "\x1b[K" << std::flush;
    else if (prog.finished_now != last)
      std::cerr << formatProgress(prog) << "\n", last = prog.finished_now;
  };
  std::map<std::size_t, Clock::time_point> started;
  int interrupted_runs = 0;
  auto on_start = [&](std::size_t i) {
    cat.markRunning(todo[i].id, utcNow());
    started[i] = Clock::now();
    ++prog.running;
  };
  auto on_finish = [&](std::size_t i, ExitStatus st) {
    --prog.running;
    const double wall = std::chrono::duration<double>(Clock::now() - started[i]).count();
    if (scenarios::stopRequested() || st.signal == SIGINT || st.signal == SIGTERM ||
        st.signal == SIGHUP) {
      cat.markQueued(todo[i].id);  // interrupted, not failed: redone on resume
      ++interrupted_runs;
      return;
    }
    ++prog.finished_now;
    record(cat, todo[i].id, out, st, wall, quiet);
    ++(cat.status(todo[i].id) == RunStatus::kDone ? prog.done : prog.failed);
  };
  std::vector<std::size_t> interrupted;
  {
    const scenarios::StopOnSignals stop;  // until the jobs have ended
    interrupted = runJobs(specs, jobs, on_start, on_finish, show, scenarios::stopRequested);
    for (std::size_t i : interrupted) cat.markQueued(todo[i].id);
  }
  if (tty && !quiet) std::cerr << "\n";
  if (!interrupted.empty() || interrupted_runs > 0 || scenarios::stopRequested()) {
    std::cerr << fmt::format("campaign {}: interrupted; run the same command to resume.\n",
                             p.campaign.name);
    throw std::runtime_error("campaign interrupted");
  }
  reportLocal(p, todo.size());
}

void requireSlurm() {
  const std::string scontrol = onPath("scontrol");
  const std::string hint =
      "start the single-node Slurm of this machine with tools/slurm/local-slurm start (as root)";
  if (scontrol.empty())
    throw core::InputError("campaign --slurm: Slurm is not installed (no scontrol on PATH); " +
                           hint);
  const std::string log =
      (fs::temp_directory_path() / fmt::format("ppsbed-scontrol-{}.log", getpid())).string();
  const ExitStatus st = runProcess({{scontrol, "ping"}, log, ""});
  const std::string text = fileTail(log, 2000);
  fs::remove(log);
  if (!st.ok() || text.find("UP") == std::string::npos)
    throw core::InputError(
        "campaign --slurm: Slurm is not running (scontrol ping: " + lastLine(text) + "); " + hint);
}

void submitSlurm(Prepared& p, int tasks, bool wait, bool quiet) {
  const fs::path out = fs::absolute(p.dir);
  const int n = static_cast<int>(p.catalog->pending().size());
  if (n == 0) return collect(out.string(), quiet, true);
  const int t = std::max(1, std::min(tasks > 0 ? tasks : 16, n));
  fs::create_directories(out / "slurm");
  const fs::path script = out / "slurm" / "campaign.sbatch";
  writeAtomically(
      script,
      fmt::format("#!/bin/sh\n#SBATCH --job-name=ppsbed-{}\n#SBATCH --output={}/slurm/task-%a.out\n"
                  "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
                  "exec {} campaign --shard \"$SLURM_ARRAY_TASK_ID\" --shards {} --shard-dir {}\n",
                  p.campaign.name, out.string(), selfExecutable(), t, out.string()));
  std::vector<std::string> argv = {onPath("sbatch"), "--parsable",
                                   fmt::format("--array=0-{}", t - 1)};
  if (wait) argv.push_back("--wait");
  argv.push_back(script.string());
  const std::string log = (out / "slurm" / "sbatch.log").string();
  const ExitStatus st = runProcess({argv, log, ""});
  const std::string text = fileTail(log, 4000);
  if (!st.ok() && !wait)
    throw std::runtime_error("sbatch failed (" + st.describe() + "): " + lastLine(text));
  std::cerr << fmt::format(
      "campaign {}: {} run(s) submitted as Slurm job {} ({} array tasks){}\n", p.campaign.name, n,
      lastLine(text.substr(0, text.find('\n'))), t,
      wait ? "" : fmt::format("; then: ppsbed campaign --collect {}", out.string()));
  if (wait) collect(out.string(), quiet, true);
}

namespace {
// DIR's catalogue, or invalid_argument saying the folder is not a campaign.
std::unique_ptr<CampaignCatalog> openCampaign(const std::string& dir) {
  const fs::path cat = fs::path(dir) / "catalog.sqlite";
  if (!fs::exists(cat))
    throw core::InputError(
        dir + ": not a campaign folder (no catalog.sqlite; make one with ppsbed campaign)");
  try {
    return std::make_unique<CampaignCatalog>(cat.string());
  } catch (const std::runtime_error& e) {
    throw core::InputError(std::string(e.what()) + " (make one with ppsbed campaign)");
  }
}
}  // namespace

void runShard(const std::string& dir, int shard, int shards) {
  if (shards < 1 || shard < 0 || shard >= shards)
    throw core::InputError(
        fmt::format("campaign --shard {} --shards {}: expected 0 ≤ shard < shards", shard, shards));
  const fs::path out(dir);
  std::vector<PendingRun> mine;
  std::string scenario;
  {
    auto cat = openCampaign(dir);  // read only here: the submitting process is gone
    scenario = cat->meta("scenario").value_or("");
    for (auto& r : cat->pending())
      if (r.idx % shards == shard) mine.push_back(std::move(r));
  }
  const std::string self = selfExecutable();
  for (const auto& r : mine) {
    const fs::path exit_file = out / "logs" / (r.id + ".exit");
    if (fs::exists(exit_file)) continue;  // done by an earlier attempt of this task
    const auto t0 = Clock::now();
    const ExitStatus st = runProcess({runArgv(self, scenario, r.overrides, r.out_dir),
                                      (out / "logs" / (r.id + ".log")).string(), ""});
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    if (st.signal == SIGINT || st.signal == SIGTERM) return;  // the task is being cancelled
    writeAtomically(exit_file, fmt::format("{} {} {}\n", st.code, st.signal, wall));
  }
}

void collect(const std::string& dir, bool quiet, bool strict) {
  if (!strict && !fs::exists(fs::path(dir) / "catalog.sqlite")) return;
  auto cat = openCampaign(dir);
  const fs::path out(dir);
  int merged = 0;
  for (const auto& r : cat->pending()) {
    std::ifstream in(out / "logs" / (r.id + ".exit"));
    ExitStatus st;
    double wall = 0;
    if (!(in >> st.code >> st.signal >> wall)) continue;  // not finished yet
    record(*cat, r.id, out, st, wall, quiet);
    ++merged;
  }
  auto counts = cat->counts();
  std::cout << fmt::format(
      "campaign {}: {} merged; {} done, {} failed, {} to run; catalogue {}\n",
      cat->meta("name").value_or("?"), merged, counts[RunStatus::kDone], counts[RunStatus::kFailed],
      counts[RunStatus::kQueued] + counts[RunStatus::kRunning], (out / "catalog.sqlite").string());
}

}  // namespace ppsbed::tools::batch
