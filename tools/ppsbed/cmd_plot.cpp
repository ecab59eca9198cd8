// ppsbed plot RUN_DIR [--out DIR] [--only NAME ...] [--dpi N]
//
// The paper's figure panels of one run folder as PNG files (default RUN_DIR/figures):
// distance–activation per robot part, joint velocities inside their adaptive bounds,
// end-effector error, clearance and ISO/TS 15066 margin, and the paper-style overview.
// The drawing is tools/plot/plot_run.py (matplotlib), run with /usr/bin/python3: the
// Debian interpreter that owns python3-matplotlib.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/input/files.hpp"
#include "tools/ppsbed/command.hpp"

#include "tools/batch/process.hpp"

namespace {
namespace fs = std::filesystem;

constexpr const char* kDefaultPython = "/usr/bin/python3";

// The interpreter: /usr/bin/python3, or $PPSBED_PYTHON (tests use it to check the message
// for a Python without matplotlib).
std::string python() {
  const char* env = std::getenv("PPSBED_PYTHON");
  return env && *env ? env : kDefaultPython;
}

struct PlotArgs {
  std::string run_dir, out;
  std::vector<std::string> only;
  int dpi = 110;
};

// tools/plot/plot_run.py of the source tree ($PPSBED_SOURCE_DIR overrides the built-in path).
std::string plotScript() {
  const char* env = std::getenv("PPSBED_SOURCE_DIR");
  const fs::path root = env && *env ? fs::path(env) : fs::path(PPSBED_SOURCE_DIR);
  const fs::path script = root / "tools" / "plot" / "plot_run.py";
  if (!ppsbed::core::input::pathExists(script))
    throw std::runtime_error(script.string() +
                             ": the plotting script is missing (set PPSBED_SOURCE_DIR to the "
                             "ppsbed source tree)");
  return script.string();
}

namespace bt = ppsbed::tools::batch;

void run(const PlotArgs& a) {
  if (a.run_dir.empty()) throw ppsbed::cli::UsageError("plot: a run folder is required");
  if (!fs::is_directory(a.run_dir))
    throw ppsbed::cli::UsageError(a.run_dir + ": run folder does not exist");
  for (const char* f : {"timeseries.csv", "config.yaml"})
    if (!ppsbed::core::input::pathExists(fs::path(a.run_dir) / f))
      throw ppsbed::cli::UsageError(a.run_dir + ": not a run folder (no " + f +
                                    "; make one with ppsbed run)");
  if (a.dpi < 30 || a.dpi > 600) throw ppsbed::cli::UsageError("plot: --dpi must be in [30, 600]");
  const std::string py = python();
  if (!ppsbed::core::input::pathExists(py))
    throw std::runtime_error(py +
                             " is missing: install the Debian packages python3 and "
                             "python3-matplotlib");
  // matplotlib first, so its absence gets one clear line instead of a traceback.
  bt::ProcessSpec check{{py, "-c", "import matplotlib, numpy"}, "/dev/null", ""};
  if (!bt::runProcess(check).ok())
    throw std::runtime_error(
        "matplotlib is not importable by " + py +
        ": install the Debian package python3-matplotlib (apt-get install python3-matplotlib)");
  const std::string out = a.out.empty() ? (fs::path(a.run_dir) / "figures").string() : a.out;
  bt::ProcessSpec p{
      {py, plotScript(), a.run_dir, "--out", out, "--dpi", std::to_string(a.dpi)}, "", ""};
  for (const auto& o : a.only) {
    p.argv.push_back("--only");
    p.argv.push_back(o);
  }
  const bt::ExitStatus st = bt::runProcess(p);
  if (st.code == 2)
    throw ppsbed::cli::UsageError("plot: the plotting script rejected its input (see above)");
  if (!st.ok())
    throw std::runtime_error("plot: " + py + " plot_run.py ended with " + st.describe());
}

void setup(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  app.add_option("run_dir", a->run_dir, "a run folder (ppsbed run --out DIR)");
  app.add_option("--out", a->out, "where the PNG files go (default RUN_DIR/figures)");
  app.add_option("--only", a->only,
                 "draw only these figures (distance_activation, joint_velocities, ee_error, "
                 "clearance, overview)")
      ->take_all();
  app.add_option("--dpi", a->dpi, "resolution of the PNG files (default 110)");
  app.callback([a] { run(*a); });
}

const ppsbed::cli::Registration reg{
    "plot", "Draw the paper's figure panels of a run folder as PNG files", setup};

}  // namespace
