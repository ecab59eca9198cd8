#pragma once
// The `pps:` section of a scenario file, for the runner:
//   pps:
//     profile: hri2018        # a file stem in <models_dir>/profiles
//     threshold: 0.2          # activation that triggers avoidance
//     models_dir: ""          # "" = the repository's models/pps
#include <yaml-cpp/yaml.h>

#include "core/config/schema.hpp"
#include "core/pps/pps.hpp"

namespace ppsbed::core::pps {

config::NodePtr ppsConfigSchema();

// Loads the model a resolved `pps:` section describes. `file` names the scenario in
// messages; bad values and unknown profiles: config::ConfigError naming file and key.
PpsModel loadPpsModelFromConfig(const YAML::Node& resolved, const std::string& file);

}  // namespace ppsbed::core::pps
