// ppsbed pps curve [--profile NAME] [--valence V] [--threshold T] [--models DIR]: prints the
// modulated activation a(d)·(1 + V) against the field input d as CSV (1 mm steps, 0 to
// 0.45 m) after two comment lines, the second giving the threshold crossing distance.
// ppsbed pps layout [--models DIR]: prints the taxel layout (part, frame, id, position and
// normal in the part's frame) as CSV; with --scenario FILE [--set k=v ...], the layout a run
// of that scenario uses (its robot profile's taxel files and generated taxels included).
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "core/pps/pps.hpp"
#include "scenarios/skin_taxels.hpp"
#include "tools/ppsbed/command.hpp"

namespace {

namespace pps = ppsbed::core::pps;

struct Options {
  std::string profile = "hri2018";
  std::string models_dir = pps::defaultPpsModelDir();
  double valence = 0.0;
  double threshold = pps::kDefaultThreshold;
  std::string scenario;           // layout: the run's
  std::vector<std::string> sets;  // its overrides
};

void printCurve(const Options& o) {
  if (!(o.valence >= -1.0 && o.valence <= 1.0))
    throw ppsbed::cli::UsageError("pps curve: --valence must be in [-1, 1], got " +
                                  std::to_string(o.valence));
  if (!(o.threshold > 0.0 && o.threshold <= 2.0))
    throw ppsbed::cli::UsageError("pps curve: --threshold must be in (0, 2], got " +
                                  std::to_string(o.threshold));
  const pps::ActivationProfile p = pps::loadNamedProfile(o.models_dir, o.profile);
  const auto crossing = pps::crossingDistance(p, o.valence, o.threshold);
  char buf[128];
  std::printf("# profile %s (%s), valence %g, threshold %g\n", p.name.c_str(), p.source.c_str(),
              o.valence, o.threshold);
  if (crossing) {
    std::printf("# crossing_m %.4f\n", *crossing);
  } else {
    std::printf("# crossing_m none (the curve is below the threshold at 0 m or above it at %g m)\n",
                p.field.d_max);
  }
  std::string out = "d_m,activation\n";
  for (int i = 0; i <= 450; ++i) {
    const double d = i * 1e-3;
    std::snprintf(buf, sizeof buf, "%.3f,%.6f\n", d,
                  pps::modulate(pps::activation(p, d), o.valence));
    out += buf;
  }
  std::fputs(out.c_str(), stdout);
}

void printLayout(const Options& o) {
  namespace sc = ppsbed::scenarios;
  const pps::TaxelLayout l =
      o.scenario.empty() ? pps::loadTaxelLayout(o.models_dir + "/taxels.csv") : [&] {
        const sc::Scenario s = sc::loadScenario(o.scenario, o.sets);
        return sc::runPpsModel(s, sc::loadRobot(s)).layout;
      }();
  std::printf("# %d taxels from %s\n", l.size(), l.source.c_str());
  std::printf("part,frame,id,x,y,z,nx,ny,nz\n");
  for (int s = 0; s < ppsbed::core::kNumSkinParts; ++s)
    for (const pps::Taxel& t : l.parts[s])
      std::printf("%s,%s,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                  std::string(ppsbed::core::kSkinPartNames[s]).c_str(),
                  std::string(ppsbed::core::kSkinPartFrames[s]).c_str(), t.id, t.p_LT.x(),
                  t.p_LT.y(), t.p_LT.z(), t.n_L.x(), t.n_L.y(), t.n_L.z());
}

void setup(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  app.require_subcommand(1);
  auto* curve = app.add_subcommand("curve", "activation against distance (CSV) and the crossing");
  curve->add_option("--profile", opts->profile, "profile name in MODELS/profiles")
      ->capture_default_str();
  curve->add_option("--valence", opts->valence, "valence θ of the stimulus, in [-1, 1]")
      ->capture_default_str();
  curve->add_option("--threshold", opts->threshold, "activation threshold")->capture_default_str();
  curve->add_option("--models", opts->models_dir, "PPS model folder")->capture_default_str();
  curve->callback([opts] { printCurve(*opts); });
  auto* layout = app.add_subcommand("layout", "the taxel layout (CSV)");
  layout->add_option("--models", opts->models_dir, "PPS model folder")->capture_default_str();
  layout->add_option("--scenario", opts->scenario, "the layout a run of this scenario uses");
  layout->add_option("--set", opts->sets, "scenario override a.b=value (with --scenario)");
  layout->callback([opts] { printLayout(*opts); });
}

const ppsbed::cli::Registration reg{"pps", "peripersonal space: activation curves, taxel layout",
                                    setup};

}  // namespace
