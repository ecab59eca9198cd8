// ppsbed run SCENARIO.yaml [--set k=v ...] [--seed N] [--out DIR] [--video] [--force]
#include <fmt/format.h>

#include <iostream>

#include "scenarios/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tools/ppsbed/command.hpp"

namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  long seed = -1;
  std::string out;
  bool video = false, force = false, describe = false, print_config = false, quiet = false;
};

void run(const RunArgs& a) {
  namespace sc = ppsbed::scenarios;
  if (a.describe) {
    std::cout << "key\ttype\tdefault\tdescription\n"
              << ppsbed::core::config::describe(*sc::scenarioSchema());
    return;
  }
  if (a.scenario.empty()) throw ppsbed::cli::UsageError("run: a scenario file is required");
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
  const sc::RunResult r = sc::runScenario(s, o);
  std::cout << fmt::format(
      "{}: {:.1f} s simulated in {:.2f} s ({:.3g}x real time; setup {:.2f} s); min clearance "
      "{:.3f} m; {} contact(s); results in {}\n",
      s.name, r.sim_time_s, r.stages.loop, r.real_time_factor, r.stages.setup, r.min_clearance_m,
      r.contacts, r.out_dir);
}

void setup(CLI::App& app) {
  auto* a = new RunArgs;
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
