// ppsbed batch SWEEP.yaml [--jobs N] [--out DIR] [--force] [--retry-failed]
//
// Runs every combination of a sweep (tools/batch/sweep.hpp) as its own `ppsbed run`
// process, at most N at a time, each in DIR/runs/<id> (its output in DIR/logs/<id>.log),
// and catalogues them in DIR/catalog.sqlite (tools/batch/catalog.hpp). Running the
// same command again resumes: done and failed runs are kept, runs left "running" by a
// killed batch are redone. Every combination is checked before the first run starts.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "core/input/files.hpp"
#include "core/input/text.hpp"
#include "scenarios/stop_request.hpp"
#include "tools/batch/catalog.hpp"
#include "tools/batch/process.hpp"
#include "tools/batch/progress.hpp"
#include "tools/batch/sweep.hpp"
#include "tools/ppsbed/command.hpp"

namespace {
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;
using Clock = std::chrono::steady_clock;

struct BatchArgs {
  std::string sweep, out;
  int jobs = 1;
  bool force = false, retry_failed = false, describe = false, quiet = false;
};

bool folderIsEmpty(const fs::path& p) {
  return fs::is_directory(p) && fs::directory_iterator(p) == fs::directory_iterator();
}

// The run's error text for the catalogue: how it ended and the end of its output.
std::string failureText(const bt::ExitStatus& st, const std::string& log) {
  std::string tail = bt::fileTail(log, 4000);
  return st.describe() + (tail.empty() ? "" : "\n" + tail);
}

std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// Usage errors of the flags, before anything is read.
void checkArgs(const BatchArgs& a) {
  if (a.sweep.empty()) throw ppsbed::cli::UsageError("batch: a sweep file is required");
  for (const std::string* p : {&a.sweep, &a.out})
    ppsbed::core::input::check<ppsbed::cli::UsageError>(
        ppsbed::core::input::firstInvalidUtf8(*p) == std::string::npos, "batch", "a UTF-8 path",
        [&] { return ppsbed::core::input::quote(*p); });
  if (a.jobs < 1)
    throw ppsbed::cli::UsageError("batch: --jobs must be at least 1, got " +
                                  std::to_string(a.jobs));
}

// Makes the output folder ready; true when the catalogue is new (false: this sweep's own,
// resumed). A folder holding something else needs --force.
bool prepareOutput(const BatchArgs& a, const fs::path& out, const fs::path& catalog_path,
                   const std::string& plan) {
  bool fresh = true;
  if (ppsbed::core::input::pathExists(out)) {
    if (!fs::is_directory(out))
      throw ppsbed::cli::UsageError(out.string() + ": exists and is not a folder");
    if (ppsbed::core::input::pathExists(catalog_path)) {
      bt::Catalog probe(catalog_path.string());
      if (probe.meta("plan") == plan) {
        fresh = false;
      } else if (!a.force) {
        throw ppsbed::cli::UsageError(
            out.string() + ": holds the catalogue of a different sweep (" +
            probe.meta("sweep").value_or("?") +
            "); use another --out, or --force to start a new catalogue there");
      } else {
        probe.reset();
      }
    } else if (!folderIsEmpty(out) && !a.force) {
      throw ppsbed::cli::UsageError(
          out.string() +
          ": output folder exists (use --force to start a batch in it, or another --out)");
    }
  }
  fs::create_directories(out / "runs");
  fs::create_directories(out / "logs");
  return fresh;
}

// The runs still queued in the catalogue, each as its `ppsbed run` process.
struct Queue {
  std::vector<const bt::SweepRun*> todo;
  std::vector<bt::ProcessSpec> specs;
};
Queue queuedRuns(bt::Catalog& catalog, const bt::Sweep& sweep,
                 const std::vector<bt::SweepRun>& runs, const fs::path& out) {
  const std::string self = bt::selfExecutable();
  Queue q;
  for (const auto& r : runs) {
    if (catalog.status(r.id) != bt::RunStatus::kQueued) continue;
    bt::ProcessSpec p;
    p.argv = {self, "run", sweep.scenario};
    for (const auto& o : r.overrides) {
      p.argv.push_back("--set");
      p.argv.push_back(o);
    }
    if (r.seed >= 0) {
      p.argv.push_back("--seed");
      p.argv.push_back(std::to_string(r.seed));
    }
    p.argv.insert(p.argv.end(), {"--out", (out / "runs" / r.id).string(), "--quiet", "--force"});
    p.log_path = (out / "logs" / (r.id + ".log")).string();
    q.todo.push_back(&r);
    q.specs.push_back(std::move(p));
  }
  return q;
}

// The queued runs' progress: the catalogue updated as each starts and ends, the progress
// line on stderr (rewritten in place on a terminal).
class BatchRun {
 public:
  BatchRun(const BatchArgs& a, bt::Catalog& catalog, const fs::path& out, const Queue& q, int total)
      : a_(a), catalog_(catalog), out_(out), q_(q), tty_(isatty(STDERR_FILENO)) {
    auto counts = catalog.counts();
    prog_.total = total;
    prog_.done = counts[bt::RunStatus::kDone];
    prog_.failed = counts[bt::RunStatus::kFailed];
  }

  // The progress line: rewritten in place on a terminal, else printed when a run ends.
  void show(bool force_line) {
    if (a_.quiet) return;
    prog_.elapsed_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    const std::string line = bt::formatProgress(prog_);
    if (tty_) {
      std::cerr << "\r" << line << "\x1b[K" << std::flush;
    } else if (force_line || prog_.finished_now != last_printed_) {
      std::cerr << line << "\n";
      last_printed_ = prog_.finished_now;
    }
  }

  // A run starts: marked running in the catalogue.
  void onStart(std::size_t i) {
    catalog_.markRunning(q_.todo[i]->id, bt::utcNow());
    started_[i] = Clock::now();
    ++prog_.running;
  }

  // A run ends: done, failed (with its log's last line) or, when interrupted, queued again.
  void onFinish(std::size_t i, bt::ExitStatus st) {
    --prog_.running;
    const double wall = std::chrono::duration<double>(Clock::now() - started_[i]).count();
    const std::string& id = q_.todo[i]->id;
    // A child stopped by a signal, or one that stopped itself on one (exit 128 + SIGINT or
    // SIGTERM: `ppsbed run` writes an "interrupted" summary and exits so).
    const bool child_interrupted = st.signal == SIGINT || st.signal == SIGTERM ||
                                   st.signal == SIGHUP || st.code == 128 + SIGINT ||
                                   st.code == 128 + SIGTERM;
    if (ppsbed::scenarios::stopRequested() || child_interrupted) {
      catalog_.markQueued(id);  // interrupted, not failed: redone on resume
      ++interrupted_runs_;
      return;
    }
    ++prog_.finished_now;
    if (st.ok()) {
      try {
        catalog_.markDone(id, bt::utcNow(), wall,
                          bt::readSummaryFigures((out_ / "runs" / id / "summary.json").string()));
        ++prog_.done;
        return;
      } catch (const std::runtime_error& e) {
        catalog_.markFailed(id, bt::utcNow(), wall, 0, e.what());
      }
    } else {
      catalog_.markFailed(id, bt::utcNow(), wall, st.code, failureText(st, q_.specs[i].log_path));
    }
    ++prog_.failed;
    if (!a_.quiet) {
      if (tty_) std::cerr << "\r\x1b[K";
      std::cerr << fmt::format("run {} failed ({}): {}\n", id, st.describe(),
                               lastLine(bt::fileTail(q_.specs[i].log_path, 2000)));
    }
  }

  // Runs the queue; when interrupted, the number of runs sent back to the queue.
  std::optional<std::size_t> runAll() {
    std::vector<std::size_t> interrupted;
    {
      const ppsbed::scenarios::StopOnSignals stop;
      show(true);
      interrupted = bt::runJobs(
          q_.specs, a_.jobs, [&](std::size_t i) { onStart(i); },
          [&](std::size_t i, bt::ExitStatus st) { onFinish(i, st); }, [&] { show(false); },
          ppsbed::scenarios::stopRequested);
      for (std::size_t i : interrupted) catalog_.markQueued(q_.todo[i]->id);
    }
    if (tty_ && !a_.quiet) std::cerr << "\n";
    if (!interrupted.empty() || interrupted_runs_ > 0 || ppsbed::scenarios::stopRequested())
      return interrupted.size() + interrupted_runs_;
    return std::nullopt;
  }

 private:
  const BatchArgs& a_;
  bt::Catalog& catalog_;
  const fs::path& out_;
  const Queue& q_;
  const bool tty_;
  bt::Progress prog_;
  const Clock::time_point t0_ = Clock::now();
  int last_printed_ = -1;
  std::map<std::size_t, Clock::time_point> started_;
  int interrupted_runs_ = 0;
};

void run(const BatchArgs& a) {
  if (a.describe) {
    std::cout << "key\ttype\tdefault\tdescription\n"
              << ppsbed::core::config::describe(*bt::sweepSchema());
    return;
  }
  checkArgs(a);
  // Everything is checked before the first run starts.
  const bt::Sweep sweep = bt::loadSweep(a.sweep);
  const std::vector<bt::SweepRun> runs = bt::expandSweep(sweep);
  bt::validateSweep(sweep, runs);
  const fs::path out = a.out.empty() ? fs::path("runs") / ("sweep_" + sweep.name) : fs::path(a.out);
  // Every path a child gets must be one the system takes (a 5,000-character --out is bad
  // input here, not 126 in every child).
  for (const auto& r : runs) {
    ppsbed::core::input::checkPathLength((out / "runs" / r.id).string(), "run folder");
    ppsbed::core::input::checkPathLength((out / "logs" / (r.id + ".log")).string(), "run log");
  }
  const fs::path catalog_path = out / "catalog.sqlite";
  const std::string plan = bt::planOf(sweep, runs);
  const bool fresh = prepareOutput(a, out, catalog_path, plan);

  bt::Catalog catalog(catalog_path.string());
  if (fresh) {
    catalog.setMeta("plan", plan);
    catalog.setMeta("sweep", a.sweep);
    catalog.setMeta("scenario", sweep.scenario);
    catalog.setMeta("created", bt::utcNow());
    catalog.setMeta("ppsbed_version", PPSBED_VERSION);
  }
  for (const auto& r : runs) catalog.addRun(r, (out / "runs" / r.id).string());
  const int requeued = catalog.requeueRunning();
  const int retried = a.retry_failed ? catalog.requeueFailed() : 0;
  const Queue queue = queuedRuns(catalog, sweep, runs, out);

  auto counts = catalog.counts();
  std::cerr << fmt::format(
      "batch {}: {} run(s), {} to do ({} done, {} failed before{}{}), {} at a time → {}\n",
      sweep.name, runs.size(), queue.todo.size(), counts[bt::RunStatus::kDone],
      counts[bt::RunStatus::kFailed],
      requeued ? fmt::format(", {} interrupted redone", requeued) : "",
      retried ? fmt::format(", {} failed retried", retried) : "", a.jobs, out.string());

  BatchRun batch(a, catalog, out, queue, static_cast<int>(runs.size()));
  if (const auto back = batch.runAll()) {
    std::cerr << fmt::format(
        "batch {}: interrupted; {} run(s) back in the queue. Run the same command to resume.\n",
        sweep.name, *back);
    throw ppsbed::cli::Exit{130};
  }
  counts = catalog.counts();
  std::cout << fmt::format("batch {}: {} done, {} failed of {}; catalogue {}\n", sweep.name,
                           counts[bt::RunStatus::kDone], counts[bt::RunStatus::kFailed],
                           runs.size(), catalog_path.string());
  if (counts[bt::RunStatus::kFailed] > 0)
    throw std::runtime_error(
        fmt::format("batch {}: {} run(s) failed (their errors are in the catalogue's runs.error)",
                    sweep.name, counts[bt::RunStatus::kFailed]));
}

void setup(CLI::App& app) {
  auto a = std::make_shared<BatchArgs>();
  app.add_option("sweep", a->sweep, "sweep file (scenarios/sweeps/*.yaml)");
  app.add_option("--jobs,-j", a->jobs, "runs at a time (default 1)");
  app.add_option("--out", a->out, "output folder (default runs/sweep_<name>)");
  app.add_flag("--force", a->force, "start a batch in a folder that holds something else");
  app.add_flag("--retry-failed", a->retry_failed, "redo the runs that failed before");
  app.add_flag("--describe", a->describe,
               "print every sweep key with its type, default and description");
  app.add_flag("--quiet", a->quiet, "no progress bar");
  app.callback([a] { run(*a); });
}

const ppsbed::cli::Registration reg{
    "batch", "Run a sweep of scenarios in parallel into one SQLite catalogue (resumable)", setup};

}  // namespace
