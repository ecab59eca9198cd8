// ppsbed report DIR
//
// The report of a campaign folder: merges runs that finished outside this process (Slurm)
// into the catalogue, computes the PPS threshold distances of the runs' valences (the
// activation threshold's crossing on each run's profile, core/pps crossingDistance — what
// `ppsbed pps curve` prints), and draws DIR/report.html with PNGs in DIR/report/ through
// tools/report/campaign_report.py (matplotlib, /usr/bin/python3).
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/input/files.hpp"
#include "core/pps/pps.hpp"
#include "core/pps/profile.hpp"
#include "scenarios/scenario.hpp"
#include "tools/batch/campaign_catalog.hpp"
#include "tools/batch/campaign_runner.hpp"
#include "tools/batch/process.hpp"
#include "tools/ppsbed/command.hpp"

namespace {
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;
namespace pps = ppsbed::core::pps;

std::string sourceFile(const std::string& rel) {
  const char* env = std::getenv("PPSBED_SOURCE_DIR");
  const fs::path p = fs::path(env && *env ? env : PPSBED_SOURCE_DIR) / rel;
  if (!ppsbed::core::input::pathExists(p))
    throw std::runtime_error(p.string() +
                             " is missing (set PPSBED_SOURCE_DIR to the ppsbed source tree)");
  return p.string();
}

// valence → threshold crossing distance (m) over the done runs' hands and head, per profile.
nlohmann::ordered_json thresholdDistances(const std::string& dir) {
  bt::CampaignCatalog cat((fs::path(dir) / "catalog.sqlite").string());
  std::map<std::string, pps::ActivationProfile> profiles;
  std::map<double, std::optional<double>> by_valence;
  for (const auto& id : cat.idsWithStatus(bt::RunStatus::kDone)) {
    const auto s =
        ppsbed::scenarios::loadScenario((fs::path(dir) / "runs" / id / "config.yaml").string());
    const YAML::Node p = ppsbed::scenarios::section(s, "pps");
    const std::string name = p["profile"].as<std::string>();
    if (!profiles.count(name))
      profiles.emplace(name, pps::loadNamedProfile(pps::defaultPpsModelDir(), name));
    for (auto k : {ppsbed::core::Keypoint::kLeftHand, ppsbed::core::Keypoint::kRightHand,
                   ppsbed::core::Keypoint::kHead}) {
      const double v = s.valence[static_cast<int>(k)];
      if (!by_valence.count(v))
        by_valence[v] = pps::crossingDistance(profiles.at(name), v, p["threshold"].as<double>());
    }
  }
  nlohmann::ordered_json j, m = nlohmann::ordered_json::object();
  for (const auto& [v, d] : by_valence)
    m[fmt::format("{:g}", v)] = d ? nlohmann::ordered_json(*d) : nullptr;
  j["valence_to_distance_m"] = m;
  return j;
}

void run(const std::string& dir) {
  if (dir.empty()) throw ppsbed::cli::UsageError("report: a campaign folder is required");
  bt::collect(dir, true, true);  // not a campaign: invalid_argument (exit 2)
  const fs::path figs = fs::path(dir) / "report";
  fs::create_directories(figs);
  const std::string thresholds = (figs / "thresholds.json").string();
  std::ofstream(thresholds) << thresholdDistances(dir).dump(2) << "\n";
  const bt::ExitStatus st =
      bt::runProcess({{"/usr/bin/python3", sourceFile("tools/report/campaign_report.py"), dir,
                       "--thresholds", thresholds},
                      "",
                      ""});
  if (st.code == 2)
    throw ppsbed::cli::UsageError("report: " + dir + ": nothing to report on (see above)");
  if (!st.ok())
    throw std::runtime_error("report: /usr/bin/python3 campaign_report.py ended with " +
                             st.describe() + " (needs python3-matplotlib and python3-pandas)");
}

void setup(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.add_option("folder", *dir, "campaign folder (ppsbed campaign --out DIR)");
  app.callback([dir] { run(*dir); });
}

const ppsbed::cli::Registration reg{
    "report", "HTML report of a campaign: contact rates, clearances, onsets, where it fails",
    setup};

}  // namespace
