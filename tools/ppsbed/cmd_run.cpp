// ppsbed run SCENARIO.yaml [--set k=v ...] [--seed N] [--out DIR] [--video] [--force]
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/input/files.hpp"
#include "core/input/text.hpp"
#include "scenarios/run_status.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/stop_request.hpp"
#include "tools/ppsbed/command.hpp"
#include "tools/ppsbed/episode_table.hpp"

namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long seed = -1;
  std::string out;
  bool video = false, force = false, describe = false, print_config = false, quiet = false;
};

// A path the system refuses, or a folder that holds a run (without --force), is bad input.
void checkOutputFolder(const std::string& out, bool force) {
  ppsbed::core::input::checkPathLength(out, "--out");
  if (ppsbed::core::input::pathExists(out) && !force)
    throw ppsbed::cli::UsageError(out +
                                  ": output folder exists (use --force to replace its files)");
}

// Runs with SIGINT/SIGTERM stopping the run at the next control period. A run that does not
// complete leaves a summary.json that says so ("interrupted" or "failed"), and no *.partial
// file; an interrupted run ends the command with status 128 + the signal (130, 143).
ppsbed::scenarios::RunResult runWithStatus(const ppsbed::scenarios::Scenario& s,
                                           const ppsbed::scenarios::RunOptions& o) {
  namespace sc = ppsbed::scenarios;
  namespace fs = std::filesystem;
  // Only a folder this run made or was allowed to replace gets a failure summary.
  const bool ours = !ppsbed::core::input::pathExists(o.out_dir) || o.force;
  sc::StopOnSignals signals;
  try {
    return sc::runScenario(s, o);
  } catch (const sc::RunInterrupted& stop) {
    sc::removePartialFiles(o.out_dir);
    sc::writeInterruptedSummary(s, o.out_dir, stop);
    std::cerr << fmt::format(
        "\nppsbed run: {}: {}; partial files removed, {}/summary.json says \"interrupted\"\n",
        s.name, stop.what(), o.out_dir);
    throw ppsbed::cli::Exit{128 + stop.signal()};
  } catch (const std::exception& e) {
    if (ours && fs::is_directory(o.out_dir)) {
      try {
        sc::removePartialFiles(o.out_dir);
        sc::writeFailedSummary(s, o.out_dir, e.what());
      } catch (const std::exception&) {  // the run's own error is the one to report
      }
    }
    throw;
  }
}

void run(const RunArgs& a) {
  namespace sc = ppsbed::scenarios;
  if (a.describe) {
    std::cout << "key\ttype\tdefault\tdescription\n"
              << ppsbed::core::config::describe(*sc::scenarioSchema());
    return;
  }
  if (a.scenario.empty()) throw ppsbed::cli::UsageError("run: a scenario file is required");
  // Paths go into summary.json and config.yaml, which are UTF-8.
  for (const std::string* p : {&a.scenario, &a.out})
    ppsbed::core::input::check<ppsbed::cli::UsageError>(
        ppsbed::core::input::firstInvalidUtf8(*p) == std::string::npos, "run", "a UTF-8 path",
        [&] { return ppsbed::core::input::quote(*p); });
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("seed=" + std::to_string(a.seed));
  const sc::Scenario s = sc::loadScenario(a.scenario, sets);
  if (a.print_config) {
    std::cout << ppsbed::core::config::toYaml(s.resolved);
    return;
  }
  sc::RunOptions o;
  o.out_dir = a.out.empty() ? "runs/" + s.name : a.out;
  o.force = a.force;
  o.video = a.video;
  o.quiet = a.quiet;
  checkOutputFolder(o.out_dir, o.force);
  const sc::RunResult r = runWithStatus(s, o);
  std::cout << fmt::format(
      "{}: {:.1f} s simulated in {:.2f} s ({:.3g}x real time; setup {:.2f} s); min clearance "
      "{:.3f} m; {} contact(s); results in {}\n",
      s.name, r.sim_time_s, r.stages.loop, r.real_time_factor, r.stages.setup, r.min_clearance_m,
      r.contacts, r.out_dir);
  // The approach episodes in which the avoidance set in (all of them in summary.json).
  if (!a.quiet) {
    std::ifstream in(std::filesystem::path(r.out_dir) / "summary.json");
    const auto summary = nlohmann::json::parse(in, nullptr, false);
    if (!summary.is_discarded()) std::cout << ppsbed::tools::episodeTable(summary);
  }
}

void setup(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("scenario", a->scenario, "scenario file (scenarios/*.yaml)");
  app.add_option("--set", a->sets, "override a key: a.b=value (repeatable)")->take_all();
  app.add_option("--seed", a->seed, "seed of the run (same as --set seed=N)");
  app.add_option("--out", a->out, "output folder (default runs/<scenario name>)");
  app.add_flag("--video", a->video, "also write video.mp4 of the left camera with overlays");
  app.add_flag("--force", a->force, "replace the files of an existing output folder");
  app.add_flag("--print-config", a->print_config, "print the resolved configuration and exit");
  app.add_flag("--describe", a->describe,
               "print every scenario key with its type, default and description");
  app.add_flag("--quiet", a->quiet, "no progress line");
  app.callback([a] { run(*a); });
}

const ppsbed::cli::Registration reg{"run", "Run a scenario headless and write its results folder",
                                    setup};

}  // namespace
