// ppsbed regress [--baselines results/baselines] [--tolerance M] [--quick] [--update]
//                [--add SCENARIO --name NAME --set k=v ... --seed N] [--jobs N] [--keep DIR]
//
// Re-runs every baseline (tools/batch/baseline.hpp) as `ppsbed run` processes and
// compares: a minimum clearance that dropped by more than the tolerance, more contacts, or
// outputs that are not deterministic (the two runs of a baseline differ; with --quick, one
// run whose digests differ from the baseline) fail the check: the table is printed and
// the exit status is 1. --update rewrites the baseline files from the new runs (after the
// determinism check); --add makes a new baseline.
#include <fmt/format.h>
#include <stdlib.h>

#include <csignal>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/input/files.hpp"
#include "scenarios/atomic_file.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/stop_request.hpp"
#include "tools/batch/baseline.hpp"
#include "tools/batch/digest.hpp"
#include "tools/batch/process.hpp"
#include "tools/ppsbed/command.hpp"

namespace {
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;

struct RegressArgs {
  std::string baselines = "results/baselines";
  double tolerance = 0.01;
  bool quick = false, update = false, verbose = false;
  int jobs = 2;
  std::string keep;
  std::string add, name;
  std::vector<std::string> sets;
  long seed = -1;
};

// The runs' temporary folder, removed however regress ends (a failure, an exception, a
// signal: SIGINT and SIGTERM stop the runs and come back here).
struct TempFolder {
  std::string path;
  ~TempFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

// A run to make for one baseline: its folder and the process that writes it.
struct Planned {
  std::size_t baseline;
  std::string dir;
  bt::ProcessSpec spec;
};

// Usage errors of the flags, before anything is read.
void checkArgs(const RegressArgs& a) {
  if (!(a.tolerance >= 0.0)) throw ppsbed::cli::UsageError("regress: --tolerance must be >= 0 (m)");
  if (a.jobs < 1) throw ppsbed::cli::UsageError("regress: --jobs must be at least 1");
  if (!a.add.empty() && !a.update) throw ppsbed::cli::UsageError("regress: --add needs --update");
  if (a.add.empty() && (!a.sets.empty() || a.seed >= 0 || !a.name.empty()))
    throw ppsbed::cli::UsageError(
        "regress: --set, --seed and --name describe a new baseline: use them with --add");
}

// The baseline --add describes, checked (its scenario exists and loads with its overrides).
bt::Baseline newBaseline(const RegressArgs& a) {
  if (!fs::is_directory(a.baselines)) fs::create_directories(a.baselines);
  bt::Baseline b;
  b.name = a.name.empty() ? fs::path(a.add).stem().string() : a.name;
  ppsbed::core::input::checkSafeName(b.name,
                                     a.name.empty() ? "--add (the name of its file)" : "--name");
  const fs::path file = fs::path(a.baselines) / (b.name + ".json");
  b.file = file.string();
  // The scenario path as seen from the baseline's folder.
  b.scenario = fs::relative(fs::absolute(a.add), fs::absolute(a.baselines)).string();
  if (!ppsbed::core::input::pathExists(a.add))
    throw ppsbed::core::config::ConfigError(a.add + ": cannot open file");
  b.overrides = a.sets;
  // The seed is pinned in the baseline (the scenario's own when --seed is not given).
  const auto scenario = ppsbed::scenarios::loadScenario(b.scenarioPath(), b.overrides);
  b.seed = a.seed >= 0 ? a.seed : static_cast<long>(scenario.seed);
  ppsbed::scenarios::loadScenario(b.scenarioPath(), b.runOverrides());
  return b;
}

// Where the runs go: --keep, or a temporary folder that `temp` removes.
std::string workFolder(const RegressArgs& a, TempFolder& temp) {
  std::string work = a.keep;
  if (work.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "ppsbed-regress-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("regress: cannot make a temporary folder");
    work = temp.path = tmpl;
  } else {
    ppsbed::core::input::checkPathLength(work, "--keep folder");
    if (ppsbed::core::input::pathExists(work) && !fs::is_empty(work))
      throw ppsbed::cli::UsageError(work + ": --keep folder exists and is not empty");
  }
  fs::create_directories(work);
  return work;
}

// `repeats` runs of every baseline as `ppsbed run` processes, in WORK/NN_name/{a,b}.
std::vector<Planned> planRuns(const std::vector<bt::Baseline>& baselines, const std::string& work,
                              int repeats) {
  const std::string self = bt::selfExecutable();
  std::vector<Planned> plan;
  for (std::size_t i = 0; i < baselines.size(); ++i) {
    const bt::Baseline& b = baselines[i];
    for (int k = 0; k < repeats; ++k) {
      Planned p;
      p.baseline = i;
      p.dir = (fs::absolute(work) / fmt::format("{:02d}_{}", i, b.name) / (k == 0 ? "a" : "b"))
                  .string();
      fs::create_directories(fs::path(p.dir).parent_path());
      p.spec.argv = {self, "run", b.scenario};
      for (const auto& o : b.overrides) {
        p.spec.argv.push_back("--set");
        p.spec.argv.push_back(o);
      }
      if (b.seed >= 0) {
        p.spec.argv.push_back("--seed");
        p.spec.argv.push_back(std::to_string(b.seed));
      }
      p.spec.argv.insert(p.spec.argv.end(), {"--out", p.dir, "--quiet"});
      p.spec.cwd = b.folder();
      p.spec.log_path = p.dir + ".log";
      plan.push_back(std::move(p));
    }
  }
  return plan;
}

// Runs the plan `jobs` at a time; SIGINT or SIGTERM stops them and ends regress with 128 + N.
std::vector<bt::ExitStatus> runPlan(const std::vector<Planned>& plan, int jobs,
                                    const std::string& work, const TempFolder& temp) {
  std::vector<bt::ProcessSpec> specs;
  for (const auto& p : plan) specs.push_back(p.spec);
  std::vector<bt::ExitStatus> status(plan.size());
  const ppsbed::scenarios::StopOnSignals stop;
  bt::runJobs(
      specs, jobs, nullptr, [&](std::size_t i, bt::ExitStatus st) { status[i] = st; }, nullptr,
      ppsbed::scenarios::stopRequested);
  if (const int signal = ppsbed::scenarios::stopRequested()) {
    std::cerr << fmt::format(
        "regress: interrupted by {}; {}\n", signal == SIGINT ? "SIGINT" : "SIGTERM",
        temp.path.empty() ? "runs kept in " + work : "its temporary folder is removed");
    throw ppsbed::cli::Exit{128 + signal};
  }
  return status;
}

// The rows of one baseline whose runs are `mine` (indices into plan): a failed run, or with
// --update the baseline written (if deterministic), or the comparison. Returns whether it failed.
bool checkBaseline(const RegressArgs& a, const bt::Baseline& b, const std::string& target,
                   const std::vector<Planned>& plan, const std::vector<bt::ExitStatus>& status,
                   const std::vector<std::size_t>& mine, std::vector<bt::CheckRow>& rows) {
  bool runs_ok = true;
  for (std::size_t j : mine)
    if (!status[j].ok()) {
      std::string tail = bt::fileTail(plan[j].spec.log_path, 300);
      while (!tail.empty() && tail.back() == '\n') tail.pop_back();
      std::replace(tail.begin(), tail.end(), '\n', ' ');
      rows.push_back(
          {b.name, "run", "-", "-", "-", "FAIL (" + status[j].describe() + "): " + tail, true});
      runs_ok = false;
    }
  if (!runs_ok) return true;
  const std::string& da = plan[mine[0]].dir;
  const std::optional<std::string> db =
      mine.size() > 1 ? std::optional(plan[mine[1]].dir) : std::nullopt;
  if (a.update) {
    // A new baseline must itself be deterministic.
    if (db && bt::runDigests(da) != bt::runDigests(*db)) {
      rows.push_back({b.name, "sha256", "-", "-", "-",
                      "FAIL (not deterministic; baseline not written)", true});
      return true;
    }
    const auto doc = bt::makeBaseline(b.name, b.scenario, b.overrides, b.seed, da);
    ppsbed::scenarios::writeFileAtomically(target, doc.dump(2) + "\n");
    rows.push_back({b.name, "baseline", "-", "-", "-", "written to " + target, false});
    return false;
  }
  bt::CompareOptions opt;
  opt.tolerance_m = a.tolerance;
  opt.quick = a.quick;
  opt.verbose = a.verbose;
  bool failed = false;
  for (auto& r : bt::compareWithBaseline(b, da, db, opt)) {
    failed = failed || r.failed;
    rows.push_back(std::move(r));
  }
  return failed;
}

void run(const RegressArgs& a) {
  checkArgs(a);
  // All baselines are read and checked (scenario exists and loads) before any run.
  std::vector<bt::Baseline> baselines;
  if (!a.add.empty())
    baselines.push_back(newBaseline(a));
  else
    for (const auto& f : bt::listBaselines(a.baselines)) baselines.push_back(bt::loadBaseline(f));
  std::vector<std::string> targets;  // the JSON file each baseline is written to with --update
  for (const auto& b : baselines) targets.push_back(b.file);

  TempFolder temp;
  const std::string work = workFolder(a, temp);
  const std::vector<Planned> plan = planRuns(baselines, work, a.quick ? 1 : 2);
  std::cerr << fmt::format("regress: {} baseline(s), {} run(s), {} at a time\n", baselines.size(),
                           plan.size(), a.jobs);
  const std::vector<bt::ExitStatus> status = runPlan(plan, a.jobs, work, temp);

  std::vector<bt::CheckRow> rows;
  bool failed = false;
  for (std::size_t i = 0; i < baselines.size(); ++i) {
    std::vector<std::size_t> mine;
    for (std::size_t j = 0; j < plan.size(); ++j)
      if (plan[j].baseline == i) mine.push_back(j);
    failed = checkBaseline(a, baselines[i], targets[i], plan, status, mine, rows) || failed;
  }
  std::cout << bt::formatTable(rows);
  if (failed) {
    std::cout
        << (temp.path.empty()
                ? fmt::format("regress: FAILED (runs kept in {})\n", work)
                : "regress: FAILED (to keep the runs for a look, run again with --keep DIR)\n");
    throw ppsbed::cli::Exit{1};
  }
  std::cout << fmt::format("regress: {} baseline(s) {}\n", baselines.size(),
                           a.update ? "written" : "ok");
}

void setup(CLI::App& app) {
  auto a = std::make_shared<RegressArgs>();
  app.add_option("--baselines", a->baselines,
                 "folder of baseline JSON files (default results/baselines)");
  app.add_option("--tolerance", a->tolerance,
                 "allowed drop of a minimum clearance (m, default 0.01)");
  app.add_flag("--quick", a->quick,
               "one run per baseline; its output digests must equal the baseline's");
  app.add_flag("--update", a->update,
               "write the baseline files from new runs instead of comparing");
  app.add_option("--add", a->add, "with --update: make a new baseline of this scenario file");
  app.add_option("--name", a->name,
                 "with --add: the baseline's name (default the scenario's file name)");
  app.add_option("--set", a->sets, "with --add: an override of the new baseline (repeatable)")
      ->take_all();
  app.add_option("--seed", a->seed, "with --add: the new baseline's seed");
  app.add_option("--jobs,-j", a->jobs, "runs at a time (default 2)");
  app.add_option("--keep", a->keep,
                 "write the runs here and keep them (default a temporary folder)");
  app.add_flag("--verbose,-v", a->verbose,
               "every pair and digest in the table, not only the minimum and failures");
  app.callback([a] { run(*a); });
}

const ppsbed::cli::Registration reg{
    "regress", "Re-run the baselines: minimum clearances and determinism", setup};

}  // namespace
