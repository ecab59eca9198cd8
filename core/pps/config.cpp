#include "core/pps/config.hpp"

namespace ppsbed::core::pps {

config::NodePtr ppsConfigSchema() {
  return config::Map(
      {{"profile",
        config::String("hri2018", "activation profile (file stem in models_dir/profiles)")},
       {"threshold",
        config::Double(kDefaultThreshold, "activation that triggers avoidance", 1e-3, 2.0)},
       {"models_dir", config::String("", "PPS model folder (\"\" = the repository's models/pps)")}},
      "peripersonal space");
}

PpsModel loadPpsModelFromConfig(const YAML::Node& resolved, const std::string& file) {
  std::string dir = resolved["models_dir"].as<std::string>();
  if (dir.empty()) dir = defaultPpsModelDir();
  const std::string profile = resolved["profile"].as<std::string>();
  try {
    return loadPpsModel(dir, profile, resolved["threshold"].as<double>());
  } catch (const config::ConfigError& e) {
    throw config::ConfigError(file + ": key 'pps.profile' ('" + profile + "'): " + e.what());
  }
}

}  // namespace ppsbed::core::pps
