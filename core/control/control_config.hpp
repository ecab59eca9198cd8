#pragma once
// The controller's parameters in YAML: the schema of the `control:` node of a scenario
// file (defaults, ranges, descriptions) and the conversion of a resolved node into
// ControllerParams. Angles and angular velocities are given in degrees in the file
// (`_deg` keys) and converted to rad here; everything else is SI.
#include <string>

#include "core/config/schema.hpp"
#include "core/control/params.hpp"

namespace ppsbed::core::control {

// The schema node for `control:` (embed it in a scenario schema under that key).
config::NodePtr controllerSchema();

// `node` must have been resolved against controllerSchema() (all defaults present).
// Cross-field problems (e.g. waypoints missing for reference.kind: waypoints) throw
// config::ConfigError naming `file` and the key.
ControllerParams controllerParamsFromYaml(const YAML::Node& node, const std::string& file,
                                          const std::string& key_prefix = "control");

}  // namespace ppsbed::core::control
